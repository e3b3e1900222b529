// N environments of one layout stepped together, as Gymnasium 1.x's vector environments do, for the Python
// module's make_vec_env and for anyone batching decisions: one call steps every environment, over threads,
// into flat arrays. Each environment has its own engine, so the results are the same whatever the thread
// count.
//
// Autoreset is Gymnasium's NEXT_STEP mode (its default): the step that ends an episode returns the final
// observation with terminated or truncated set; the next step() of that environment ignores its action,
// starts a new episode and returns the new episode's first observation with reward 0 and neither flag set.
// SAME_STEP (Stable-Baselines3's VecEnv convention) is selectable: the step that ends an episode resets that
// environment at once and returns the new episode's first observation with the ended episode's reward and
// flags (as Gymnasium's SAME_STEP does), the new episode's first info (tau 0, discount 1, no contact) in the
// info fields, and the ended step's observation and info kept beside them (StepBatch::final_*).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "cfq/world/environment.hpp"

namespace cfq::world {

// One batch of outcomes, an entry per environment (structure of arrays, so that each can be handed out as one
// array).
struct StepBatch {
  std::vector<double> position;  // 2 per environment: x, y
  std::vector<double> velocity;  // 2 per environment: vx, vy
  std::vector<double> heading;   // rad in [-pi, pi): a differential drive's orientation (holonomic: 0)
  std::vector<int> cell;
  std::vector<int> patch;
  std::vector<double> reward;
  std::vector<double> discount;
  std::vector<double> tau;
  std::vector<double> time;  // since the episode's reset, in seconds (grid world: steps)
  std::vector<std::uint8_t> terminated;
  std::vector<std::uint8_t> truncated;
  std::vector<std::uint8_t> collided;
  std::vector<int> contacts;
  std::vector<std::uint8_t> restarted;
  std::vector<std::uint8_t> reset;  // this entry is the first observation of a new episode (autoreset)
  // Autoreset::same_step: where `reset` is set after a step, the observation and info that ended the episode
  // (Gymnasium's "final_obs" and "final_info").
  std::vector<double> final_position;  // 2 per environment
  std::vector<double> final_velocity;  // 2 per environment
  std::vector<double> final_heading;
  std::vector<int> final_cell;
  std::vector<int> final_patch;
  std::vector<double> final_discount;
  std::vector<double> final_tau;
  std::vector<double> final_time;
  std::vector<std::uint8_t> final_collided;
  std::vector<int> final_contacts;
  std::vector<std::uint8_t> final_restarted;

  void resize(int count);
};

// The most environments one VectorEnvironment holds: 10,000 grid worlds took 3.6 GB (0.36 MB each, their
// per-environment copies of the lattice's tables), so 4,096 stay within the lattice's own budget of about
// 1.5 GB (scenario/config.hpp). 100,000 ended in MemoryError after 35 s.
inline constexpr int max_vector_environments = 4096;

// When an environment whose episode ended starts the next one: at the next step (Gymnasium's NEXT_STEP, its
// default) or in the step that ended it (SAME_STEP, as Stable-Baselines3's vector environments do).
enum class Autoreset { next_step, same_step };

// The threads a VectorEnvironment steps over unless told: one. Every step ends at a barrier, so on a loaded
// machine a second thread that the scheduler preempts stalls the whole step: 8 Box2D houses on 2 threads
// fell from 148k decisions/s (idle) to 36k with one busy process beside them and to 1k with two, where one
// thread held 107k, 108k and 58k (docs/python.md, tools/bench/python_vector_env.py --load).
inline constexpr int default_vector_threads = 1;

class VectorEnvironment {
 public:
  // `threads` 0 = all cores; at most scenario::max_threads. `count` at most max_vector_environments.
  VectorEnvironment(std::shared_ptr<const Layout> layout, int count, int threads = default_vector_threads,
                    Autoreset autoreset = Autoreset::next_step);

  [[nodiscard]] int count() const { return static_cast<int>(environments_.size()); }
  [[nodiscard]] const Layout& layout() const { return *layout_; }
  [[nodiscard]] Autoreset autoreset() const { return autoreset_; }

  // Starts an episode in every environment; with a seed, environment i is reseeded with seed + i first (as
  // Gymnasium's vector reset(seed=...)); the first reset without one seeds environment i from the scenario's
  // seed and i, later ones continue each stream. Fills `out` with the first observations (reset set, flags
  // clear).
  void reset(std::optional<std::uint64_t> seed, StepBatch& out);
  // The same with a seed for each environment (count() of them; an empty one continues that environment's
  // stream, or on the first reset starts it from the scenario's seed and i as above).
  void reset(const std::vector<std::optional<std::uint64_t>>& seeds, StepBatch& out);
  // One decision in every environment; actions has count() entries. Throws std::logic_error before the
  // first reset, and std::out_of_range, before any environment moves, when an action is outside [0, |A|).
  void step(const int* actions, StepBatch& out);

 private:
  std::shared_ptr<const Layout> layout_;
  std::vector<std::unique_ptr<Environment>> environments_;
  std::vector<std::uint8_t> ended_;  // the last step ended the episode: the next one resets
  int threads_;
  Autoreset autoreset_;
  bool seeded_ = false;
};

}  // namespace cfq::world
