#include "core/trajectory.hpp"

namespace bowc {

Trajectory replay(const MotionModel& model, const State& start, const std::vector<Control>& controls) {
  Trajectory t;
  t.model = std::string(model.name());
  t.dt = model.dt();
  t.controls = controls;
  t.states.reserve(controls.size() + 1);
  t.states.push_back(start);
  for (const auto& u : controls) t.states.push_back(model.step(t.states.back(), u));
  return t;
}

}  // namespace bowc
