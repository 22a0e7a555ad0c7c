#pragma once
// The bridge between a forward and a backward tree: a real solution of the two-point
// boundary value problem  x(0) = from,  x(T) = to  (every state component), found by
// Levenberg-Marquardt shooting over a short piecewise-constant control sequence, with the
// controls in the unit cube (projected onto it after each step) and a finite-difference
// Jacobian. The result is the model's own integration of its controls: its end is checked,
// not assumed.
#include <optional>
#include <vector>

#include "model/motion_model.hpp"
#include "model/steering.hpp"

namespace bowc {

struct BridgeOptions {
  int blocks = 4;            // piecewise-constant control blocks
  int max_iterations = 30;
  double tolerance = 1e-7;   // max-norm of the end-state error (angles modulo 2 pi)
  // Horizons of at least this many velocity lags (MotionModel::velocity_lag_s) are tried
  // when the speed-based one is shorter, with settle_blocks control blocks.
  double settle_lags = 8.0;
  int settle_blocks = 3;
};

// Solves with `steps` control steps; nullopt when it does not converge to tolerance.
std::optional<Bridge> solve_bridge(const MotionModel& model, const State& from, const State& to, int steps,
                                   const BridgeOptions& options, BridgeCounters& counters);

// Tries a few durations around the one the states' speeds suggest, then (for models whose
// velocities lag their commands by much) durations long enough for the lag to settle.
std::optional<Bridge> solve_bridge_auto(const MotionModel& model, const State& from, const State& to,
                                        const BridgeOptions& options, BridgeCounters& counters);

}  // namespace bowc
