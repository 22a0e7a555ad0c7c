#pragma once
// A goal that is a whole state (Dynobench's: pose, and velocities for second-order systems),
// reached within a tolerance of a weighted distance: the sum over the model's distance
// groups (MotionModel::distance_groups: position, heading, ...) of weight times the group's
// Euclidean distance, angles compared modulo 2 pi. Dynobench's weights per system are in its
// model files ("distance_weights"); this sum reproduces the goal distances its reference
// solutions record (tests/io/dynobench_test.cpp).
#include <string>
#include <vector>

#include "model/motion_model.hpp"

namespace bowc {

struct GoalState {
  State state;
  std::vector<double> weights;  // one per distance group of the model
  double tolerance = 0.0;
};

double weighted_distance(const MotionModel& m, const std::vector<double>& weights, const State& a, const State& b);

inline bool reaches(const MotionModel& m, const GoalState& g, const State& s) {
  return weighted_distance(m, g.weights, s, g.state) <= g.tolerance;
}

}  // namespace bowc
