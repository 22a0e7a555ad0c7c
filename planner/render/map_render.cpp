#include "render/map_render.hpp"

#include <algorithm>
#include <cmath>

namespace bowc {

namespace {

struct View {
  Vec3 lo, hi;
  double scale;  // pixels per metre
  int w, h;
  double px(double x) const { return (x - lo[0]) * scale; }
  double py(double y) const { return (hi[1] - y) * scale; }  // image row 0 is the top
};

}  // namespace

Image render_world(const World& world, const RenderScene& scene, const RenderOptions& options) {
  View v;
  v.lo = world.bounds().min;
  v.hi = world.bounds().max;
  const double wx = v.hi[0] - v.lo[0], wy = v.hi[1] - v.lo[1];
  v.scale = options.max_pixels / std::max(wx, wy);
  v.w = std::max(1, static_cast<int>(std::lround(wx * v.scale)));
  v.h = std::max(1, static_cast<int>(std::lround(wy * v.scale)));
  Image img(v.w, v.h, {250, 250, 250});

  const bool is3d = world.dimension() == 3;
  const int levels = is3d ? 24 : 1;
  const double zlo = v.lo[2], zhi = v.hi[2];
  for (int y = 0; y < v.h; ++y) {
    for (int x = 0; x < v.w; ++x) {
      Vec3 p(v.lo[0] + (x + 0.5) / v.scale, v.hi[1] - (y + 0.5) / v.scale, 0.0);
      if (!is3d) {
        const double c = world.clearance(p);
        if (c <= 0.0) {
          img.set(x, y, {40, 40, 48});
        } else {
          // Faint clearance bands make the free space's shape readable.
          const double band = std::fmod(c, 1.0) < 0.04 ? 12.0 : 0.0;
          const auto g = static_cast<std::uint8_t>(std::clamp(250.0 - band - 10.0 * std::exp(-c), 0.0, 255.0));
          img.set(x, y, {g, g, g});
        }
        continue;
      }
      int top = -1;
      for (int k = levels - 1; k >= 0; --k) {
        p[2] = zlo + (zhi - zlo) * (k + 0.5) / levels;
        if (world.clearance(p) <= 0.0) {
          top = k;
          break;
        }
      }
      if (top >= 0) {
        const double t = static_cast<double>(top + 1) / levels;
        const auto g = static_cast<std::uint8_t>(std::lround(170 - 130 * t));
        img.set(x, y, {g, g, static_cast<std::uint8_t>(g + 10)});
      }
    }
  }

  // Scale bar: 1 m (or 5 m on large maps) in the lower-left corner.
  const double bar_m = std::max(wx, wy) > 25 ? 5.0 : 1.0;
  if (options.scale_bar) img.line(10, v.h - 12, 10 + bar_m * v.scale, v.h - 12, {200, 30, 30}, 3);

  if (!scene.path.empty()) {
    for (std::size_t k = 0; k + 1 < scene.path.size(); ++k) {
      const double s = k < scene.speeds.size() ? scene.speeds[k] / std::max(1e-9, scene.max_speed) : 0.5;
      img.line(v.px(scene.path[k][0]), v.py(scene.path[k][1]), v.px(scene.path[k + 1][0]),
               v.py(scene.path[k + 1][1]), ramp(s), std::max(2.0, options.max_pixels / 400.0));
    }
  }
  const double rr = std::max(2.0, scene.robot_radius * v.scale);
  // Draws the footprint rectangles of one role; false when there are none.
  auto draw_boxes = [&](SceneBox::Role role, Rgb fill, Rgb edge, double alpha, double width) {
    bool any = false;
    for (const SceneBox& b : scene.boxes) {
      if (b.role != role) continue;
      any = true;
      std::vector<std::pair<double, double>> pts;
      for (const auto& c : b.corners) pts.emplace_back(v.px(c[0]), v.py(c[1]));
      if (alpha > 0.0) img.convex_polygon(pts, fill, alpha);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto& [ax, ay] = pts[i];
        const auto& [bx, by] = pts[(i + 1) % pts.size()];
        img.line(ax, ay, bx, by, edge, width);
      }
    }
    return any;
  };
  draw_boxes(SceneBox::Role::Path, {}, {70, 70, 90}, 0.0, 1.0);
  if (scene.goal) {
    img.disc(v.px((*scene.goal)[0]), v.py((*scene.goal)[1]), std::max(3.0, scene.goal_radius * v.scale),
             {220, 40, 40}, 0.35);
    img.circle(v.px((*scene.goal)[0]), v.py((*scene.goal)[1]), std::max(3.0, scene.goal_radius * v.scale),
               {200, 30, 30}, 2);
  }
  if (!draw_boxes(SceneBox::Role::Goal, {220, 40, 40}, {120, 20, 20}, 0.4, 2.0) && scene.goal)
    img.circle(v.px((*scene.goal)[0]), v.py((*scene.goal)[1]), rr, {120, 20, 20}, 1);
  if (scene.start) {
    const double sx = v.px((*scene.start)[0]), sy = v.py((*scene.start)[1]);
    if (!draw_boxes(SceneBox::Role::Start, {30, 160, 60}, {20, 110, 40}, 0.6, 2.0)) {
      img.disc(sx, sy, rr, {30, 160, 60}, 0.6);
      img.circle(sx, sy, rr, {20, 110, 40}, 2);
    }
    const double len = std::max(3 * rr, 12.0);
    img.line(sx, sy, sx + len * std::cos(scene.start_heading), sy - len * std::sin(scene.start_heading),
             {20, 110, 40}, 2);
  }
  return img;
}

}  // namespace bowc
