#pragma once
// Synthetic vector maps written to a temp dir, each with an analytic twin (computed by
// world_test_support.hpp, not by planner/world) to check the loaders and the World against.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"
#include "world/world_test_support.hpp"

namespace bowc::test {

struct SyntheticMap {
  std::filesystem::path file;
  int dim = 2;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::vector<std::array<Vec3, 2>> boxes;
  std::vector<std::pair<Vec3, double>> balls;
  std::vector<std::vector<std::array<double, 2>>> polygons;
  std::vector<std::vector<Tri>> meshes;

  double exact(const Vec3& p) const {
    double d = walls_sd(p, lo, hi, dim);
    for (const auto& b : boxes) d = std::min(d, box_sd(p, b[0], b[1], dim));
    for (const auto& b : balls) d = std::min(d, ball_sd(p, b.first, b.second, dim));
    for (const auto& poly : polygons) d = std::min(d, polygon_sd(p, poly));
    for (const auto& m : meshes) d = std::min(d, brute_mesh_sd(p, m));
    return d;
  }
};

inline nlohmann::json vec(const Vec3& v, int dim) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < dim; ++i) a.push_back(v[i]);
  return a;
}

// 10 m x 8 m: a rect, a circle, a non-convex U polygon, a self-intersecting bow tie and a
// wall 5 mm thick (far thinner than a grid cell).
inline SyntheticMap synthetic_2d(const std::string& tag) {
  SyntheticMap m;
  m.dim = 2;
  m.lo = Vec3(0, 0, 0);
  m.hi = Vec3(10, 8, 0);
  m.boxes = {{Vec3(2, 2, 0), Vec3(3, 5, 0)}, {Vec3(7.0, 5.0, 0), Vec3(7.005, 7.5, 0)}};
  m.balls = {{Vec3(6, 6, 0), 0.7}};
  m.polygons = {{{5, 1}, {9, 1}, {9, 4}, {8, 4}, {8, 2}, {6, 2}, {6, 4}, {5, 4}},
                {{0.8, 6}, {3, 7.5}, {3, 6}, {0.8, 7.5}}};
  nlohmann::json j = {{"name", "synthetic-2d"}, {"dimension", 2},
                      {"bounds", {{"min", vec(m.lo, 2)}, {"max", vec(m.hi, 2)}}}};
  for (const auto& b : m.boxes) j["obstacles"].push_back({{"type", "rect"}, {"min", vec(b[0], 2)}, {"max", vec(b[1], 2)}});
  for (const auto& b : m.balls) j["obstacles"].push_back({{"type", "circle"}, {"center", vec(b.first, 2)}, {"radius", b.second}});
  for (const auto& poly : m.polygons) j["obstacles"].push_back({{"type", "polygon"}, {"points", poly}});
  m.file = temp_dir(tag) / "synthetic2d.json";
  write_json(m.file, j);
  return m;
}

// 6 m x 5 m x 4 m: a box, a sphere, a cube mesh in binary STL, a rotated cube in ASCII STL
// and a tetrahedron in OBJ (a quad-free fan, negative indices).
inline SyntheticMap synthetic_3d(const std::string& tag) {
  SyntheticMap m;
  m.dim = 3;
  m.lo = Vec3(0, 0, 0);
  m.hi = Vec3(6, 5, 4);
  m.boxes = {{Vec3(1, 1, 0), Vec3(2, 2, 2.5)}};
  m.balls = {{Vec3(4, 3.5, 2), 0.8}};
  const std::filesystem::path dir = temp_dir(tag);
  m.file = dir / "synthetic3d.json";

  const std::vector<Tri> cube = cube_triangles(Vec3(3.5, 0.5, 0.5), Vec3(4.5, 1.5, 1.5));
  write_binary_stl(dir / "cube.stl", cube);
  std::vector<Tri> rotated = cube_triangles(Vec3(-0.4, -0.4, -0.4), Vec3(0.4, 0.4, 0.4));
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.6, Vec3(0, 0, 1)) * Eigen::AngleAxisd(0.4, Vec3(1, 0, 0))).toRotationMatrix();
  for (auto& t : rotated)
    for (auto& v : t) v = R * v + Vec3(1.5, 3.5, 1.5);
  write_ascii_stl(dir / "rotated.stl", rotated);
  // A tetrahedron, outward faces, with relative (negative) indices in two faces.
  const Vec3 a(4.5, 3.5, 0.2), b(5.5, 3.8, 0.2), c(5.0, 4.6, 0.3), d(5.0, 4.0, 1.3);
  write_text(dir / "tetra.obj",
             "# tetrahedron\no tetra\nv 4.5 3.5 0.2\nv 5.5 3.8 0.2\nv 5.0 4.6 0.3\nv 5.0 4.0 1.3\n"
             "vn 0 0 1\nf 1 3 2\nf 1/1/1 2/1/1 4/1/1\nf -3 -2 -1\nf -1 -2 -4\n");
  const std::vector<Tri> tetra = {{a, c, b}, {a, b, d}, {b, c, d}, {d, c, a}};
  m.meshes = {cube, rotated, tetra};
  nlohmann::json j = {{"name", "synthetic-3d"}, {"dimension", 3},
                      {"bounds", {{"min", vec(m.lo, 3)}, {"max", vec(m.hi, 3)}}}};
  for (const auto& bx : m.boxes) j["obstacles"].push_back({{"type", "box"}, {"min", vec(bx[0], 3)}, {"max", vec(bx[1], 3)}});
  for (const auto& bl : m.balls) j["obstacles"].push_back({{"type", "sphere"}, {"center", vec(bl.first, 3)}, {"radius", bl.second}});
  for (const char* f : {"cube.stl", "rotated.stl", "tetra.obj"}) j["obstacles"].push_back({{"type", "mesh"}, {"path", f}});
  write_json(m.file, j);
  return m;
}

}  // namespace bowc::test
