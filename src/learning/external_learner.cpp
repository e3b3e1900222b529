#include "cfq/learning/external_learner.hpp"

#include <stdexcept>

namespace cfq::learning {

Learner external_learner() {
  LearnerTraits traits;
  traits.writes_tables = false;  // its tables, if any, are the caller's
  traits.external = true;
  return {"python", "a Python class given to cfq.run(agent=...)", traits,
          [](const AgentContext&) -> std::unique_ptr<Agent> {
            throw std::invalid_argument(
                "learning.algorithm: python: the agent is a Python class; run this variant with cfq.run(..., "
                "agent=YourAgent) from Python (docs/python.md)");
          }};
}

}  // namespace cfq::learning
