// A learner written in Python (`learning.algorithm: python`, docs/python.md), driven by the C++ runner: the
// agent class's start_episode, act and learn called with the GIL taken for a whole episode.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "cfq/learning/agent.hpp"
#include "cfq/learning/learner.hpp"

namespace cfq::python {

// An instance of the class `agents` names for the context's variant (one class, or a dict variant -> class),
// made with the task's description and a numpy Generator seeded from the run's seed.
[[nodiscard]] std::unique_ptr<learning::Agent> make_python_agent(const pybind11::object& agents,
                                                                 const learning::AgentContext& context,
                                                                 int run);

}  // namespace cfq::python
