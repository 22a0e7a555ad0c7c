#include "world/mesh_obstacle.hpp"

#include <gtest/gtest.h>

#include <random>

#include "util/input_error.hpp"
#include "world/world_test_support.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

std::vector<Triangle> as_triangles(const std::vector<test::Tri>& t) { return {t.begin(), t.end()}; }

void expect_matches_brute_force(const MeshObstacle& mesh, const std::vector<test::Tri>& tris,
                                const Vec3& lo, const Vec3& hi, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const double want = test::brute_mesh_sd(p, tris);
    ASSERT_NEAR(mesh.signed_distance(p), want, 1e-9) << p.transpose();
    inside += want < 0;
  }
  EXPECT_GT(inside, n / 50);  // the sample really probes the inside too
}

TEST(MeshObstacle, CubeDistancesMatchBruteForce) {
  const auto cube = test::cube_triangles(Vec3(0, 0, 0), Vec3(1, 2, 3));
  const MeshObstacle mesh(as_triangles(cube));
  EXPECT_NEAR(mesh.signed_distance(Vec3(0.5, 1, 1.5)), -0.5, 1e-12);
  EXPECT_NEAR(mesh.signed_distance(Vec3(2, 1, 1.5)), 1.0, 1e-12);
  EXPECT_NEAR(mesh.signed_distance(Vec3(2, 3, 4)), std::sqrt(3.0), 1e-12);
  expect_matches_brute_force(mesh, cube, Vec3(-1, -1, -1), Vec3(2, 3, 4), 20000, 1);
}

TEST(MeshObstacle, StlBinaryAsciiAndObjReadTheSameSolid) {
  const fs::path dir = test::temp_dir("meshio");
  auto cube = test::cube_triangles(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& t : cube)
    for (auto& v : t) v = R * v;
  test::write_binary_stl(dir / "b.stl", cube);
  test::write_ascii_stl(dir / "a.stl", cube);
  // OBJ: the same cube with quad faces, some indices relative.
  std::string obj = "# cube\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 v = R * Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    char line[128];
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    obj += line;
  }
  obj += "f 1 3 4 2\nf 5 6 8 7\nf 1/1 2/2 6/3 5/4\nf -6//1 -2//1 -1//1 -5//1\nf 1 5 7 3\nf 2 4 8 6\n";
  test::write_text(dir / "c.obj", obj);

  const auto b = read_mesh(dir / "b.stl", "f");
  const auto a = read_mesh(dir / "a.stl", "f");
  const auto o = read_mesh(dir / "c.obj", "f");
  EXPECT_EQ(b.size(), 12u);
  EXPECT_EQ(a.size(), 12u);
  EXPECT_EQ(o.size(), 12u);
  const MeshObstacle mb(b), ma(a), mo(o);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const double want = test::brute_mesh_sd(p, cube);
    EXPECT_NEAR(ma.signed_distance(p), want, 1e-9);
    EXPECT_NEAR(mo.signed_distance(p), want, 1e-9);
    EXPECT_NEAR(mb.signed_distance(p), want, 1e-6);  // binary STL stores floats
  }
}

TEST(MeshObstacle, ManyTrianglesStayExact) {
  // A finely tessellated sphere, to exercise the BVH (and its float culling) for real.
  std::vector<test::Tri> tris;
  const int nu = 64, nv = 32;
  // Shared vertices must be bit-identical for the mesh to be closed: wrap the seam and
  // place the poles explicitly.
  auto at = [&](int i, int j) {
    const Vec3 c(10, -5, 2);
    if (j == 0) return Vec3(c + Vec3(0, 0, 1.3));
    if (j == nv) return Vec3(c - Vec3(0, 0, 1.3));
    const double th = M_PI * j / nv, ph = 2 * M_PI * (i % nu) / nu;
    return Vec3(Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)) * 1.3 + c);
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
      if (j > 0) tris.push_back({a, b, d});
      if (j < nv - 1) tris.push_back({a, d, c});
    }
  ASSERT_EQ(first_open_edge(as_triangles(tris)), "");
  const MeshObstacle mesh(as_triangles(tris));
  expect_matches_brute_force(mesh, tris, Vec3(8, -7, 0), Vec3(12, -3, 4), 3000, 3);
}

TEST(MeshObstacle, OpenOrBrokenMeshesAreInputErrors) {
  const fs::path dir = test::temp_dir("meshbad");
  auto cube = test::cube_triangles(Vec3(0, 0, 0), Vec3(1, 1, 1));
  cube.pop_back();
  test::write_binary_stl(dir / "open.stl", cube);
  try {
    read_mesh(dir / "open.stl", "map.obstacles[1].path");
    FAIL() << "open mesh accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map.obstacles[1].path");
    EXPECT_NE(std::string(e.what()).find("not a closed mesh"), std::string::npos) << e.what();
  }
  test::write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  EXPECT_THROW(read_mesh(dir / "bad.obj", "f"), InputError);
  test::write_text(dir / "nan.obj", "v 0 0 nan\n");
  EXPECT_THROW(read_mesh(dir / "nan.obj", "f"), InputError);
  test::write_text(dir / "empty.obj", "# nothing\n");
  EXPECT_THROW(read_mesh(dir / "empty.obj", "f"), InputError);
  test::write_text(dir / "short.stl", "not an stl");
  EXPECT_THROW(read_mesh(dir / "short.stl", "f"), InputError);
  test::write_text(dir / "cube.ply", "ply\n");
  EXPECT_THROW(read_mesh(dir / "cube.ply", "f"), InputError);
}

}  // namespace
}  // namespace bowc
