// The discretisation constraints of Section 2.2, checked for the S level (lattice cells) and the M level
// (macro-states):
//   C1 compactness: every state's region is convex, and the free cells of a state are connected;
//   C2 neighbour-only transitions: a transition reaches only a neighbouring state (the structural part: which
//      states are neighbours; the sampled part runs the physics, `cfq check --sample N`);
//   C3 an action for every neighbour: |A| >= the number of neighbours, and each neighbour has its own action
//   whose
//      direction points to it within a tolerance.
#pragma once

#include <string>
#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"

namespace cfq::discretisation {

// C1 on M: how far (in cells) a free cell of another macro-state may lie inside the convex hull of one's
// free cells; the digitised border of two convex regions steps by up to half a cell.
inline constexpr double convexity_margin = 0.5;

struct ConstraintCheck {
  bool holds = true;
  std::string summary;                 // one line: what was checked and what was found
  std::vector<std::string> offenders;  // the first offending states, described
  std::vector<int> offending_states;   // every offending state (a cell for S, a macro-state for M), ascending
};

struct LevelReport {
  std::string level;  // "S" or "M"
  int states = 0;
  int free_states = 0;
  int max_neighbours = 0;
  ConstraintCheck c1;
  ConstraintCheck c2;
  ConstraintCheck c3;

  [[nodiscard]] bool all_hold() const { return c1.holds && c2.holds && c3.holds; }
};

struct ConstraintReport {
  int num_actions = 0;
  LevelReport s;
  LevelReport m;

  [[nodiscard]] bool all_hold() const { return s.all_hold() && m.all_hold(); }
};

// How many offenders each check lists at most.
inline constexpr std::size_t max_offenders_listed = 5;

[[nodiscard]] ConstraintReport check_constraints(const Lattice& lattice, const FreeSpace& free_space,
                                                 const MacroStates& macro_states);

// The M level alone (what a partition builder checks its result with).
[[nodiscard]] LevelReport check_macro_level(const Lattice& lattice, const FreeSpace& free_space,
                                            const MacroStates& macro_states);

// One level's part of the report.
[[nodiscard]] std::string to_text(const LevelReport& level);

// The report as the text `cfq check` prints.
[[nodiscard]] std::string to_text(const ConstraintReport& report);

}  // namespace cfq::discretisation
