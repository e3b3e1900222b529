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
  TraceRow row{episode_,
               inner_->observation(),
               action,
               false,
               0.0,
               false,
               mode_source_ ? std::string(mode_source_()) : std::string()};
  const world::StepResult result = inner_->step(action);
  row.collided = result.collided;
  row.reward = result.reward;
  row.terminated = result.terminated;
  rows_.push_back(row);
  return result;
}

void RecordingEnvironment::write_csv(const std::filesystem::path& file,
                                     const discretisation::MacroStates& macro_states) const {
  std::ostringstream csv;
  csv.precision(9);
  csv << "episode,t,x,y,vx,vy,cell,macro_state,patch,action,collided,reward,mode\n";
  for (const TraceRow& r : rows_) {
    const world::Observation& o = r.before;
    csv << r.episode << ',' << o.time << ',' << o.position.x() << ',' << o.position.y() << ','
        << o.velocity.x() << ',' << o.velocity.y() << ',' << o.cell << ','
        << (o.cell >= 0 ? macro_states.of(o.cell) : -1) << ',' << o.patch << ',' << r.action << ','
        << (r.collided ? 1 : 0) << ',' << r.reward << ',' << r.mode << '\n';
  }
  core::write_file_atomically(file, csv.str());
}

}  // namespace cfq::experiment
