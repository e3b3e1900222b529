// What an experiment keeps on disk as its jobs end, so that nothing computed is lost: each run's record (and
// its copy in output.cache), each Best-Q run's record, and what the figures show of a variant's first run.
#pragma once

#include <filesystem>
#include <string>

#include "cfq/experiment/plan.hpp"
#include "cfq/learning/agent.hpp"

namespace cfq::experiment {

// OUT/runs/VARIANT: where a variant's records (and episode files) are kept.
[[nodiscard]] std::filesystem::path runs_folder(const std::filesystem::path& out, const std::string& variant);

// "run-00042.txt" and the like.
[[nodiscard]] std::string numbered(const char* prefix, int index);

// The record of `run`, in the output's runs folder and in the cache's.
void persist_run(const RunRecord& record, const VariantSpace& space, int run);

// A run's episodes (output.episodes) as runs/VARIANT/episodes-N.csv, the lines of episodes.csv.
[[nodiscard]] std::filesystem::path episodes_file(const std::filesystem::path& runs_dir, int run);
void persist_episodes(const std::vector<EpisodeRow>& rows, const scenario::Scenario& variant,
                      const VariantSpace& space, int run);

// A Best-Q run's mean steps in its reference's folder.
void persist_best_q(double mean_steps, const Reference& reference, int run);

// What the figures show of a variant's first run: its learnt tables (with the scenario to replay them
// against), the map of its cells and greedy actions, and a few greedy episodes as a trace; copied to the
// cache.
void persist_first_run(learning::Agent& agent, const scenario::Scenario& variant, const VariantSpace& space,
                       const std::filesystem::path& out);

// The files persist_first_run writes for a variant, from one output (or cache) directory to another.
void copy_first_run(const std::filesystem::path& from, const std::filesystem::path& to,
                    const std::string& name);

// The side outputs of the first run as they were written: runs/VARIANT/first-run.txt lists each file under
// OUT with its size and FNV-1a, so that --resume finds an edited or deleted table, map or trace.
void write_first_run_manifest(const std::filesystem::path& out, const std::string& name,
                              const std::filesystem::path& runs_dir);
// What is wrong with the first run's side outputs against the manifest; empty when they are as written.
[[nodiscard]] std::string first_run_problem(const std::filesystem::path& out, const std::string& name,
                                            const std::filesystem::path& runs_dir);

}  // namespace cfq::experiment
