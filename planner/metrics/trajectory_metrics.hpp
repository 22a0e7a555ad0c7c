#pragma once
// The quality numbers every report uses (CLI, benchmark tables, API, studio), in one place.
//
//   length_m       sum of the Euclidean lengths of the segments between consecutive positions
//   duration_s     (states - 1) * dt
//   avg_speed      length_m / duration_s
//   avg_jerk       mean over k of |p[k+3] - 3 p[k+2] + 3 p[k+1] - p[k]| / dt^3, the norm of the
//                  third finite difference of position (m/s^3); 0 for fewer than 4 states
//   min_clearance  smallest clearance of the robot's disc/sphere along the straight segments
//                  between states (obstacle distance minus robot radius), sampled every 1 cm
//                  like the checker, with the exact geometry at the worst sample
#include "core/trajectory.hpp"
#include "world/world.hpp"

namespace bowc {

struct TrajectoryMetrics {
  double length_m = 0.0;
  double duration_s = 0.0;
  double avg_speed = 0.0;
  double avg_jerk = 0.0;
  double min_clearance_m = 0.0;
};

TrajectoryMetrics compute_metrics(const Trajectory& t, const MotionModel& model, const World& world,
                                  double robot_radius);

}  // namespace bowc
