#include "core/goal_state.hpp"

#include <cmath>
#include <numbers>

namespace bowc {

double weighted_distance(const MotionModel& m, const std::vector<double>& weights, const State& a, const State& b) {
  const auto groups = m.distance_groups();
  double sum = 0.0;
  for (std::size_t g = 0; g < groups.size() && g < weights.size(); ++g) {
    double sq = 0.0;
    for (int i : groups[g]) {
      double d = a[i] - b[i];
      if (m.is_angle(i)) d = std::remainder(d, 2.0 * std::numbers::pi);
      sq += d * d;
    }
    sum += weights[g] * std::sqrt(sq);
  }
  return sum;
}

}  // namespace bowc
