// Pictures of a robot whose footprint is rectangles: the rectangles are drawn where they are,
// turned by the heading, and the disc of the robot's radius is not.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/map_render.hpp"
#include "support/problem_builder.hpp"
#include "world/oriented_box.hpp"

namespace bowc {
namespace {

bool greenish(Rgb c) { return c.g > c.r + 40 && c.g > c.b + 40; }

TEST(MapRender, DrawsAFootprintRectangleTurnedByItsHeading) {
  // A 10 x 10 m empty map at 100 pixels a metre.
  const Problem p = test::make_problem(
      {{"map", {{"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}}}}, {"start", {5, 5, 0}}, {"goal", {7, 5}}});
  RenderScene scene;
  scene.start = Vec3(5, 5, 0);
  scene.start_heading = std::numbers::pi / 4;
  scene.robot_radius = 1.0;
  OrientedBox box;
  box.centre = Eigen::Vector2d(5, 5);
  box.heading = std::numbers::pi / 4;
  box.half_length = 2.0;
  box.half_width = 0.25;
  scene.boxes.push_back({SceneBox::Role::Start, box.corners()});
  RenderOptions o;
  o.scale_bar = false;
  const Image img = render_world(*p.world, scene, o);
  ASSERT_EQ(img.width(), 1000);
  // The pixel at (x, y) m.
  auto at = [](const Image& im, const Vec3& q) { return im.get(static_cast<int>(q[0] * 100), static_cast<int>((10 - q[1]) * 100)); };
  // Along the box's length (north-east), 1.5 m out: inside the rectangle.
  EXPECT_TRUE(greenish(at(img, Vec3(5 + 1.5 * std::cos(box.heading), 5 + 1.5 * std::sin(box.heading), 0))));
  // 0.6 m to the side of its axis: outside the rectangle but inside the robot's 1 m disc,
  // which a footprint replaces.
  const double side = box.heading + std::numbers::pi / 2;
  const Vec3 beside(5 + 0.6 * std::cos(side), 5 + 0.6 * std::sin(side), 0);
  EXPECT_FALSE(greenish(at(img, beside)));
  // Without the rectangle the disc is drawn there.
  scene.boxes.clear();
  EXPECT_TRUE(greenish(at(render_world(*p.world, scene, o), beside)));
}

}  // namespace
}  // namespace bowc
