#pragma once
// Pictures of worlds and plans: the map (3-D worlds as a top view, obstacles shaded by
// height), start with heading, goal region, the robot's size, and a trajectory coloured by
// speed. Used by `bowconnect render` and by maps/README.md's pictures. A robot whose
// footprint is rectangles (Dynobench's cars) is drawn as them, at the start, the goal state
// and along the trajectory, rather than as a disc.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "render/image.hpp"
#include "world/world.hpp"

namespace bowc {

// A footprint rectangle posed somewhere in the scene, by its corners (metres).
struct SceneBox {
  enum class Role { Start, Goal, Path };
  Role role = Role::Path;
  std::array<Eigen::Vector2d, 4> corners;
};

struct RenderScene {
  std::optional<Vec3> start;
  double start_heading = 0.0;
  std::optional<Vec3> goal;
  double goal_radius = 0.0;
  double robot_radius = 0.0;
  std::vector<Vec3> path;        // trajectory positions
  std::vector<double> speeds;    // one per path point, for the colour
  double max_speed = 1.0;
  // The footprint's rectangles; when some are for the start (or the goal), they are drawn
  // instead of the start's (the goal's) robot disc.
  std::vector<SceneBox> boxes;
};

struct RenderOptions {
  int max_pixels = 1000;  // the longer side of the picture
  bool scale_bar = true;  // an unlabelled bar of 1 m (5 m on large maps), lower left
};

Image render_world(const World& world, const RenderScene& scene, const RenderOptions& options = {});

}  // namespace bowc
