#pragma once
// Exact steering between two states: the controls that drive a model from one state to
// another, every component of the end state matched (OMPL's steer()). Trees of a
// bidirectional planner are joined by it; a model that has one declares it
// (MotionModel::steering()), and planners fall back to generic shooting otherwise.
#include <optional>
#include <vector>

#include "model/motion_model.hpp"

namespace bowc {

struct Bridge {
  std::vector<Control> controls;  // one per 0.1 s step
  std::vector<State> states;      // states[0] = from, states.back() ~= to
  double error = 0.0;             // the achieved max-norm end error
};

struct BridgeCounters {
  long attempts = 0;
  long solved = 0;
  long steps = 0;              // model steps simulated
  long preview_rejections = 0;  // pairs turned down on their preview (not attempted)
};

// The max-norm distance between two states, headings compared modulo 2 pi.
double state_distance(const MotionModel& model, const State& a, const State& b);

class SteeringFunction {
 public:
  virtual ~SteeringFunction() = default;
  // A cheap estimate of the steering's length from `from` to `to` (lower: easier to join),
  // or a negative value when steer() would not try the pair.
  virtual double score(const State& from, const State& to) const = 0;
  // The bridge, whose controls replay from `from` to within a tight tolerance of `to` in
  // every component, or nullopt.
  virtual std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const = 0;
  // The states of a cheap approximation of steer()'s bridge (its first guess), so that a
  // caller may turn down a pair whose approximation sweeps a wall before paying for the
  // exact bridge; empty when the steering has none (then every pair is worth steering).
  virtual std::vector<State> preview(const State& from, const State& to) const {
    (void)from;
    (void)to;
    return {};
  }
  // A lower bound of score() that costs next to nothing, so that a caller with a budget may
  // pass over a pair without scoring it (0: no bound).
  virtual double least_score(const State& from, const State& to) const {
    (void)from;
    (void)to;
    return 0.0;
  }
  // Whether it steers to moving states too; false when it reaches only states at rest (the
  // goals it was made for), so that a backward tree's moving states are beyond it and such a
  // tree joins nothing.
  virtual bool reaches_moving_states() const { return true; }
  // The steerings this one chooses among whose scores for the pair are below `budget`,
  // fastest first (a single steering: itself, if its score is), so that a caller that checks
  // each bridge for obstacles may fall back to a slower one that is free
  // (model/fastest_steering.hpp).
  virtual std::vector<const SteeringFunction*> alternatives(const State& from, const State& to, double budget) const {
    const double s = score(from, to);
    if (s >= 0.0 && s < budget) return {this};
    return {};
  }
};

}  // namespace bowc
