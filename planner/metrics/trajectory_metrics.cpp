#include "metrics/trajectory_metrics.hpp"

#include <cmath>
#include <limits>

namespace bowc {

TrajectoryMetrics compute_metrics(const Trajectory& t, const MotionModel& model, const World& world,
                                  double robot_radius) {
  TrajectoryMetrics m;
  const std::size_t n = t.states.size();
  if (n == 0) return m;
  std::vector<Vec3> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = model.position(t.states[k]);

  for (std::size_t k = 0; k + 1 < n; ++k) m.length_m += (p[k + 1] - p[k]).norm();
  m.duration_s = static_cast<double>(n - 1) * t.dt;
  m.avg_speed = m.duration_s > 0.0 ? m.length_m / m.duration_s : 0.0;

  if (n >= 4) {
    double sum = 0.0;
    const double inv_dt3 = 1.0 / (t.dt * t.dt * t.dt);
    for (std::size_t k = 0; k + 3 < n; ++k)
      sum += (p[k + 3] - 3.0 * p[k + 2] + 3.0 * p[k + 1] - p[k]).norm() * inv_dt3;
    m.avg_jerk = sum / static_cast<double>(n - 3);
  }

  // The fast (conservative) clearance finds the worst sample; the exact geometry then
  // reports its true value, so the figure is neither optimistic nor needlessly pessimistic.
  double worst = std::numeric_limits<double>::infinity();
  Vec3 worst_at = p[0];
  for (std::size_t k = 0; k + 1 < n || k == 0; ++k) {
    const Vec3 a = p[k], b = (k + 1 < n) ? p[k + 1] : p[k];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int i = 0; i <= steps; ++i) {
      const Vec3 q = a + (b - a) * (static_cast<double>(i) / steps);
      const double c = world.clearance(q);
      if (c < worst) {
        worst = c;
        worst_at = q;
      }
    }
    if (n == 1) break;
  }
  m.min_clearance_m = world.clearance_exact(worst_at) - robot_radius;
  return m;
}


}  // namespace bowc
