#include "cfq/experiment/persist.hpp"

#include <cstdio>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/best_q_record.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/recording_environment.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/scenario/emit.hpp"

namespace cfq::experiment {

std::filesystem::path runs_folder(const std::filesystem::path& out, const std::string& variant) {
  return out / "runs" / file_name(variant);
}

std::string numbered(const char* prefix, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%05d.txt", prefix, index);
  return name;
}

void persist_run(const RunRecord& record, const VariantSpace& space, int run) {
  save_record(record, space.fingerprint, run, space.runs_dir / numbered("run", run));
  if (!space.cache_dir.empty())
    save_record(record, space.fingerprint, run, space.cache_dir / numbered("run", run));
}

std::filesystem::path episodes_file(const std::filesystem::path& runs_dir, int run) {
  char name[64];
  std::snprintf(name, sizeof name, "episodes-%05d.csv", run);
  return runs_dir / name;
}

void persist_episodes(const std::vector<EpisodeRow>& rows, const scenario::Scenario& variant,
                      const VariantSpace& space, int run) {
  core::write_file_atomically(episodes_file(space.runs_dir, run),
                              episode_lines(rows, csv_field(variant.variant), run));
}

void persist_best_q(double mean_steps, const Reference& reference, int run) {
  save_best_q_record(mean_steps, reference.key, run, reference.dir / numbered("best-q", run));
}

void copy_first_run(const std::filesystem::path& from, const std::filesystem::path& to,
                    const std::string& name) {
  const auto options =
      std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive;
  for (const std::filesystem::path& part :
       {std::filesystem::path("tables") / name, std::filesystem::path("maps") / (name + ".csv"),
        std::filesystem::path("traces") / (name + ".csv")}) {
    if (!std::filesystem::exists(from / part)) continue;
    std::filesystem::create_directories((to / part).parent_path());
    std::filesystem::copy(from / part, to / part, options);
  }
}

void persist_first_run(learning::Agent& agent, const scenario::Scenario& variant, const VariantSpace& space,
                       const std::filesystem::path& out) {
  const std::string name = file_name(variant.variant);
  const learning::LearnerTraits& traits = learning::learner(variant.learning.algorithm).traits;
  if (traits.writes_tables) {
    const std::filesystem::path dir = out / "tables" / name;
    std::filesystem::create_directories(dir);
    agent.save_tables(dir);
    core::write_file_atomically(dir / "scenario.yaml", scenario::to_yaml(variant));
    const bool on_cells = !traits.tables_on_macro_states;
    const auto& lattice = space.layout->lattice();
    const learning::QTable q =
        learning::load_table("q", on_cells ? space.layout->num_states() : space.macro_states->count(),
                             lattice.num_actions(), dir / "q.txt");
    write_cell_map(*space.layout, *space.macro_states, q, on_cells, out / "maps" / (name + ".csv"));
  }
  RecordingEnvironment recording(world::make_environment(space.layout));
  core::Random random(core::derive_seed(variant.seed, variant.variant + "/trace", 0));
  for (int e = 0; e < sample_trajectories; ++e) (void)agent.greedy_episode(recording, random);
  recording.write_csv(out / "traces" / (name + ".csv"), *space.macro_states);
  if (!space.cache_dir.empty()) copy_first_run(out, space.cache_dir / "first-run", name);
}

}  // namespace cfq::experiment
