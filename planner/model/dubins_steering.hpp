#pragma once
// Exact steering for a model that drives forwards along curves of bounded curvature and has
// no velocity in its state (Dynobench's forward-only unicycles, the car with a trailer): the
// Dubins path to the target's pose as a first guess, one constant control per segment
// holding the segment's curvature, then the segments' controls solved on the model's own
// steps (model/segment_shooting.hpp) until every component of the target is met, a
// trailer's angle included. The answer is the model's replay, checked, not assumed.
#include <functional>
#include <optional>

#include "model/dubins.hpp"
#include "model/motion_model.hpp"
#include "model/segment_shooting.hpp"
#include "model/steering.hpp"

namespace bowc {

struct DubinsSteeringSpec {
  double left_radius = 0.0, right_radius = 0.0;  // the first guess's radii (m), at arc_speed
  double arc_speed = 0.0, straight_speed = 0.0;  // the first guess's speeds (m/s)
  double min_speed = 0.0;                        // no segment slower (m/s, > 0: forwards)
  double max_path = 6.0;                         // longer Dubins paths are not tried (m)
  int pieces = 1;  // each segment solved as this many pieces (more freedom for more state)
  // The control (speed first) that holds a signed curvature (1/m) at a speed.
  std::function<Control(double speed, double curvature)> control;
};

class DubinsSteering final : public SteeringFunction {
 public:
  DubinsSteering(const MotionModel& model, DubinsSteeringSpec spec) : model_(model), spec_(std::move(spec)) {}

  // The Dubins path's duration (s) at the first guess's speeds, or -1 past max_path.
  double score(const State& from, const State& to) const override;
  // The change of heading turned at arc_speed, the rest of the straight line at the faster speed.
  double least_score(const State& from, const State& to) const override;
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;
  // The first guess's own steps (before Newton moves them onto the target).
  std::vector<State> preview(const State& from, const State& to) const override;

 private:
  // Dubins paths have one radius: when one side turns tighter, a path turning only that way
  // may use its radius; any other uses the wider one.
  std::optional<DubinsPath> path(const State& from, const State& to, double* radius) const;
  // The first guess along the path: a constant control per piece; empty past max_path.
  std::vector<ControlSegment> first_guess(const State& from, const State& to) const;

  const MotionModel& model_;
  DubinsSteeringSpec spec_;
};

}  // namespace bowc
