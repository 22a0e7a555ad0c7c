#include "model/steering.hpp"

#include <cmath>
#include <numbers>

namespace bowc {

double state_distance(const MotionModel& model, const State& a, const State& b) {
  const int h = model.heading_index();
  State d = (a - b).cwiseAbs();
  d[h] = std::abs(std::remainder(a[h] - b[h], 2.0 * std::numbers::pi));
  for (int i : model.other_angle_indices()) d[i] = std::abs(std::remainder(a[i] - b[i], 2.0 * std::numbers::pi));
  return d.maxCoeff();
}

}  // namespace bowc
