#include "search/turn_round.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/robot_checks.hpp"

namespace bowc {

std::optional<TurnRound> turn_round(const Problem& p, const SteeringFunction& steering, const CostToGo& field,
                                    const State& from, double radius, double ahead, BridgeCounters& counters,
                                    const TurnRoundLimits& limits) {
  const MotionModel& m = *p.model;
  const double inv_speed = 1.0 / std::max(1e-9, m.capabilities().max_speed);
  const Vec3 origin = m.position(from);
  struct Pose {
    double promise;  // s: steered there, then the field at top speed
    State state;
  };
  std::vector<Pose> poses;
  const int n = static_cast<int>(std::floor(limits.reach / limits.spacing));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if (i * i + j * j > n * n || (i == 0 && j == 0)) continue;
      const Vec3 q(origin[0] + i * limits.spacing, origin[1] + j * limits.spacing, 0.0);
      const double c = field.at(q);
      if (!(c < CostToGo::kUnreachable)) continue;
      const Vec3 way = field.ahead(q, ahead) - q;
      if (way.head<2>().squaredNorm() < 1e-12) continue;  // the target region itself
      // At rest where the model has velocities, a trailer in line with the car.
      State s = from;
      s[0] = q[0];
      s[1] = q[1];
      s[m.heading_index()] = std::atan2(way[1], way[0]);
      for (int k : m.other_angle_indices()) s[k] = s[m.heading_index()];
      for (int k : m.velocity_indices()) s[k] = 0.0;
      const double t = steering.score(from, s);
      if (t < 0.0 || !robot_motion_free(p, s, s, radius)) continue;
      poses.push_back({t + c * inv_speed, s});
    }
  const std::size_t tries = std::min(poses.size(), static_cast<std::size_t>(std::max(0, limits.max_tries)));
  std::partial_sort(poses.begin(), poses.begin() + static_cast<std::ptrdiff_t>(tries), poses.end(),
                    [](const Pose& a, const Pose& b) { return a.promise < b.promise; });
  for (std::size_t k = 0; k < tries; ++k) {
    SteeredBridge b = steer_free(p, steering, from, poses[k].state, radius, counters);
    if (b.free) return TurnRound{std::move(*b.free), static_cast<int>(k) + 1};
  }
  return std::nullopt;
}

}  // namespace bowc
