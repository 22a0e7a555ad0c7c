#pragma once
// Steering for a first-order unicycle that cannot turn in place (a least speed above zero, as
// Dynobench's unicycle1_v1 and _v2): state [x, y, theta], control [v, omega], explicit Euler
// steps of kDt. It follows the Dubins path to the target at a radius the bounds allow, one
// constant control per segment, and then solves for the segments' controls (their step
// counts fixed) by Newton's method on the Euler steps themselves, so that the replay lands on
// the target exactly rather than near it. The result is replayed through the model and
// checked, not assumed.
#include <optional>

#include "model/dubins.hpp"
#include "model/motion_model.hpp"
#include "model/steering.hpp"

namespace bowc {

struct UnicycleBounds {
  double v_min, v_max;          // 0 < v_min <= v_max
  double omega_min, omega_max;  // omega_min < 0 < omega_max
};

class DubinsEulerSteering final : public SteeringFunction {
 public:
  // Dubins paths longer than max_path (m) are not tried; by default 6 m and one full turn
  // on the wider radius.
  DubinsEulerSteering(const MotionModel& model, UnicycleBounds bounds, double max_path = -1.0);

  // The Dubins path's length (m) between the poses, or -1 past max_path.
  double score(const State& from, const State& to) const override;
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;

 private:
  const MotionModel& model_;
  UnicycleBounds b_;
  double max_path_;
  double arc_speed_;                // the arcs' first guess: this speed, on
  double left_radius_, both_radius_;  // a radius for paths turning left only, and one for all

  std::optional<DubinsPath> path(const State& from, const State& to, double* radius) const;
};

}  // namespace bowc
