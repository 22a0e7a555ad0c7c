#pragma once
// Value types shared by every layer of the planner.
//
// States and controls are Eigen vectors with a *fixed maximum* size and a run-time length:
// the storage lives inline (no heap), so rollouts, collision checks and GP updates never
// allocate, yet one MotionModel interface serves 5-D cars and the 8-D quadrotor alike.
#include <Eigen/Core>

namespace bowc {

inline constexpr int kMaxStateDim = 8;
inline constexpr int kMaxControlDim = 4;

using State = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;
using Control = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxControlDim, 1>;

// Positions are always 3-D; 2-D worlds keep z = 0 and ignore it.
using Vec3 = Eigen::Vector3d;

}  // namespace bowc
