#include "cfq/world/vector_environment.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cfq/scenario/config.hpp"

namespace cfq::world {

namespace {

void put_observation(StepBatch& out, int i, const Observation& o) {
  out.position[2 * i] = o.position.x();
  out.position[2 * i + 1] = o.position.y();
  out.velocity[2 * i] = o.velocity.x();
  out.velocity[2 * i + 1] = o.velocity.y();
  out.heading[i] = o.heading;
  out.cell[i] = o.cell;
  out.patch[i] = o.patch;
  out.time[i] = o.time;
}

// A new episode's first info: no time spent, nothing touched.
void put_first_info(StepBatch& out, int i, const Observation& first) {
  put_observation(out, i, first);
  out.discount[i] = 1.0;
  out.tau[i] = 0.0;
  out.collided[i] = out.restarted[i] = 0;
  out.contacts[i] = 0;
  out.reset[i] = 1;
}

void put_reset(StepBatch& out, int i, const Observation& o) {
  put_first_info(out, i, o);
  out.reward[i] = 0.0;
  out.terminated[i] = out.truncated[i] = 0;
}

void put_step(StepBatch& out, int i, const StepResult& r) {
  put_observation(out, i, r.observation);
  out.reward[i] = r.reward;
  out.discount[i] = r.discount;
  out.tau[i] = r.tau;
  out.terminated[i] = r.terminated ? 1 : 0;
  out.truncated[i] = r.truncated ? 1 : 0;
  out.collided[i] = r.collided ? 1 : 0;
  out.contacts[i] = r.contacts;
  out.restarted[i] = r.restarted ? 1 : 0;
  out.reset[i] = 0;
}

// SAME_STEP: the ended step's observation and info are kept, the new episode's first take their place; the
// step's reward and flags stay (Gymnasium's SAME_STEP).
void put_same_step_reset(StepBatch& out, int i, const Observation& first) {
  out.final_position[2 * i] = out.position[2 * i];
  out.final_position[2 * i + 1] = out.position[2 * i + 1];
  out.final_velocity[2 * i] = out.velocity[2 * i];
  out.final_velocity[2 * i + 1] = out.velocity[2 * i + 1];
  out.final_heading[i] = out.heading[i];
  out.final_cell[i] = out.cell[i];
  out.final_patch[i] = out.patch[i];
  out.final_discount[i] = out.discount[i];
  out.final_tau[i] = out.tau[i];
  out.final_time[i] = out.time[i];
  out.final_collided[i] = out.collided[i];
  out.final_contacts[i] = out.contacts[i];
  out.final_restarted[i] = out.restarted[i];
  put_first_info(out, i, first);
}

}  // namespace

void StepBatch::resize(int count) {
  const auto n = static_cast<std::size_t>(count);
  for (auto* v : {&position, &velocity, &final_position, &final_velocity}) v->resize(2 * n);
  for (auto* v : {&cell, &patch, &contacts, &final_cell, &final_patch, &final_contacts}) v->resize(n);
  for (auto* v : {&reward, &discount, &tau, &time, &heading, &final_heading, &final_discount, &final_tau,
                  &final_time}) {
    v->resize(n);
  }
  for (auto* v :
       {&terminated, &truncated, &collided, &restarted, &reset, &final_collided, &final_restarted}) {
    v->resize(n);
  }
}

VectorEnvironment::VectorEnvironment(std::shared_ptr<const Layout> layout, int count, int threads,
                                     Autoreset autoreset)
    : layout_(std::move(layout)),
      ended_(static_cast<std::size_t>(std::max(count, 0)), 0),
      autoreset_(autoreset) {
  if (count < 1 || count > max_vector_environments) {
    throw std::invalid_argument("num_envs must be in [1, " + std::to_string(max_vector_environments) +
                                "], got " + std::to_string(count));
  }
  if (threads < 0 || threads > scenario::max_threads) {
    throw std::invalid_argument("threads must be in [0, " + std::to_string(scenario::max_threads) +
                                "], got " + std::to_string(threads));
  }
  threads_ = threads == 0 ? omp_get_num_procs() : threads;
  threads_ = std::min(threads_, count);
  for (int i = 0; i < count; ++i) environments_.push_back(make_environment(layout_));
}

void VectorEnvironment::reset(std::optional<std::uint64_t> seed, StepBatch& out) {
  std::vector<std::optional<std::uint64_t>> seeds(static_cast<std::size_t>(count()));
  if (seed) {
    for (std::size_t i = 0; i < seeds.size(); ++i) seeds[i] = *seed + static_cast<std::uint64_t>(i);
  }
  reset(seeds, out);
}

void VectorEnvironment::reset(const std::vector<std::optional<std::uint64_t>>& seeds, StepBatch& out) {
  if (static_cast<int>(seeds.size()) != count()) {
    throw std::invalid_argument("reset needs " + std::to_string(count()) + " seeds, got " +
                                std::to_string(seeds.size()));
  }
  out.resize(count());
  const int n = count();
#pragma omp parallel for num_threads(threads_) schedule(static) if (threads_ > 1)
  for (int i = 0; i < n; ++i) {
    // Unseeded environments would all continue the scenario's one stream: the first reset without a seed
    // gives each its own, derived from the scenario's seed.
    std::optional<std::uint64_t> own = seeds[static_cast<std::size_t>(i)];
    if (!own && !seeded_) {
      own = core::derive_seed(layout_->scenario().seed, "vector-environment", static_cast<std::uint64_t>(i));
    }
    put_reset(out, i, environments_[i]->reset(own));
    ended_[i] = 0;
  }
  seeded_ = true;
}

void VectorEnvironment::step(const int* actions, StepBatch& out) {
  // Checked here, not in the environments: an exception must not leave the parallel loop below.
  if (!seeded_) throw std::logic_error("step() before reset(): the environments start with reset()");
  const int n = count();
  const int a_count = layout_->num_actions();
  for (int i = 0; i < n; ++i) {
    if (actions[i] < 0 || actions[i] >= a_count) {
      throw std::out_of_range("action " + std::to_string(actions[i]) + " of environment " +
                              std::to_string(i) + " is not in [0, " + std::to_string(a_count) + ")");
    }
  }
  out.resize(n);
  // Dynamic: Box2D steps differ in cost (contacts, a reset), and a static split leaves a thread waiting.
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1) if (threads_ > 1)
  for (int i = 0; i < n; ++i) {
    if (ended_[i]) {
      put_reset(out, i, environments_[i]->reset());
      ended_[i] = 0;
      continue;
    }
    const StepResult result = environments_[i]->step(actions[i]);
    put_step(out, i, result);
    const bool ended = result.terminated || result.truncated;
    if (ended && autoreset_ == Autoreset::same_step) {
      put_same_step_reset(out, i, environments_[i]->reset());
      continue;
    }
    ended_[i] = ended ? 1 : 0;
  }
}

}  // namespace cfq::world
