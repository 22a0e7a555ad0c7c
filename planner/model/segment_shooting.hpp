#pragma once
// Newton's method on a few constant-control segments: each segment's step count is fixed and
// its control is solved for, on the model's own steps, until the end state matches a target
// in every component (angles modulo 2 pi). A steering function supplies the first guess (a
// Dubins path, say) and takes the exact answer. Each Newton step is the least change, weighted
// by each control's room to its bounds, that zeroes the linearised error, cut short of the
// bounds (an interior-point step); its Jacobian is by differences of the segments' rollouts.
#include <optional>
#include <vector>

#include "model/motion_model.hpp"
#include "model/steering.hpp"

namespace bowc {

struct ControlSegment {
  int steps = 0;
  Control u;       // the first guess, moved strictly inside [lo, hi]
  Control lo, hi;  // this segment's bounds
};

// The bridge from `from` along the solved segments, replayed through the model, ending
// within 1e-9 of `to`; nullopt when Newton does not converge (or the Jacobian is singular).
std::optional<Bridge> shoot_segments(const MotionModel& model, const State& from, const State& to,
                                     std::vector<ControlSegment> segments, BridgeCounters& counters);

}  // namespace bowc
