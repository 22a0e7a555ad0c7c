#pragma once
namespace bowc {
// Forward trees grow from the start in forward time; backward trees grow from the goal
// region in reverse time (MotionModel::reverse_step), so that read forward they end there.
enum class Direction { Forward, Backward };
inline const char* to_string(Direction d) { return d == Direction::Forward ? "forward" : "backward"; }
}  // namespace bowc
