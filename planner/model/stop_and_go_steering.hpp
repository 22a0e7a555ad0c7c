#pragma once
// The bicycle's steering function: stop-and-go, solving the two-point boundary value problem
// exactly where the generic shooting solver (search/bridge_solver.hpp) cannot.
//
// Why: the bicycle's state carries v and the steering angle delta, and delta changes only
// at 0.7 rad/s. Between two trees' states at speed, a 1-2 s bridge must match pose, speed
// and steering at once, which is a thin set that shooting almost never hits
// (docs/MEASUREMENTS.md, "What connecting costs").
// At rest, though, the car can turn its wheels without moving, so rest-to-rest motion can
// follow any forward Dubins path (arcs of a fixed radius and straights), stopping at each
// junction to re-steer. The bridge is therefore
//   1. brake to rest (a = -a_max, wheels held), from `from`;
//   2. a Dubins path, executed segment by segment: steer at rest, then drive the segment's
//      length from rest to rest on an exact discrete speed profile;
//   3. steer at rest to the target's steering angle, then the target's own approach: the
//      motion that accelerates from rest (wheels held) to `to`, found by reverse_step.
// The arcs are RK4-integrated, not exact circles; the tiny end error of step 2 is removed
// by re-aiming the Dubins path at the target shifted by the error (a fixed-point iteration
// on the model's own integration). The result is checked, not assumed.
#include <array>
#include <optional>

#include "model/dubins.hpp"
#include "model/motion_model.hpp"
#include "model/steering.hpp"

namespace bowc {

struct StopAndGoOptions {
  double max_path = 6.0;        // longest Dubins path (m) worth trying
  double steer_fraction = 0.95; // arcs use this fraction of delta_max (keeps off the clamp)
  double tolerance = 1e-7;      // max-norm end error, angles modulo 2 pi
};

// For a kinematic car: state [x, y, theta, v, delta], control [a, delta_rate] (bicycle.hpp).
class StopAndGoSteering final : public SteeringFunction {
 public:
  struct Car {
    double wheelbase, a_max, delta_max, rate_max, v_max;
  };
  StopAndGoSteering(const MotionModel& car, Car limits, StopAndGoOptions options = {})
      : model_(car), c_(limits), opt_(options) {}

  // The Dubins length between the poses where `from` comes to rest and where `to`'s approach
  // starts from rest (both estimated as arcs); negative when over max_path.
  double score(const State& from, const State& to) const override;
  // The stop-and-go bridge (both states within limits); nullopt when it does not reach `to`
  // within tolerance or is longer than max_path.
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;

 private:
  const MotionModel& model_;
  Car c_;
  StopAndGoOptions opt_;
};

}  // namespace bowc
