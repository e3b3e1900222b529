#include "cfq/experiment/recording_environment.hpp"

#include <sstream>

#include "cfq/core/atomic_file.hpp"

namespace cfq::experiment {

RecordingEnvironment::RecordingEnvironment(std::unique_ptr<world::Environment> inner)
    : Environment(inner->shared_layout(), inner->max_steps()), inner_(std::move(inner)) {}

world::Observation RecordingEnvironment::do_reset(core::Random& random) {
  ++episode_;
  return inner_->reset(random());
}

world::Observation RecordingEnvironment::do_reset_at(const world::Vec2& position) {
  ++episode_;
  return inner_->reset_at(position);
}

world::StepResult RecordingEnvironment::do_step(int action, core::Random&) {
  TraceRow row;
  row.episode = episode_;
  row.before = inner_->observation();
  row.action = action;
  row.mode = mode_source_ ? std::string(mode_source_()) : std::string();
  const world::StepResult result = inner_->step(action);
  row.collided = result.collided;
  row.reward = result.reward;
  row.terminated = result.terminated;
  row.truncated = result.truncated;
  row.after = result.observation;
  rows_.push_back(std::move(row));
  return result;
}

void RecordingEnvironment::write_csv(const std::filesystem::path& file,
                                     const discretisation::MacroStates& macro_states) const {
  std::ostringstream csv;
  csv.precision(9);
  csv << "episode,t,x,y,vx,vy,cell,macro_state,patch,action,collided,reward,mode,terminated\n";
  const auto write = [&](long long episode, const world::Observation& o, int action, bool collided,
                         double reward, std::string_view mode, bool terminated) {
    csv << episode << ',' << o.time << ',' << o.position.x() << ',' << o.position.y() << ',' << o.velocity.x()
        << ',' << o.velocity.y() << ',' << o.cell << ',' << (o.cell >= 0 ? macro_states.of(o.cell) : -1)
        << ',' << o.patch << ',' << action << ',' << (collided ? 1 : 0) << ',' << reward << ',' << mode << ','
        << (terminated ? 1 : 0) << '\n';
  };
  for (const TraceRow& r : rows_) {
    write(r.episode, r.before, r.action, r.collided, r.reward, r.mode, r.terminated);
    if (r.terminated || r.truncated) write(r.episode, r.after, -1, false, 0.0, "end", r.terminated);
  }
  core::write_file_atomically(file, csv.str());
}

}  // namespace cfq::experiment
