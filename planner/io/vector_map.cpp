#include "io/vector_map.hpp"

#include <cstdio>

#include <cmath>

#include "util/folder_name.hpp"
#include "util/input_error.hpp"
#include "io/map_fields.hpp"
#include "world/map_limits.hpp"
#include "world/mesh_obstacle.hpp"
#include "world/occupancy_geometry.hpp"
#include "io/inline_occupancy.hpp"
#include "world/occupancy_map.hpp"
#include "world/primitives.hpp"
#include "world/sdf_builder.hpp"

namespace bowc {
namespace {

using namespace map_fields;
namespace fs = std::filesystem;

// One ring of cells beyond the bounds, so the walls are in the grid and off-grid reads are
// already deep in obstacle.
constexpr int kPad = 1;

int read_dimension(const nlohmann::json& map, const std::string& prefix) {
  auto it = map.find("dimension");
  if (it == map.end()) return 2;
  const std::string f = child(prefix, "dimension");
  if (!it->is_number() || (it->get<double>() != 2.0 && it->get<double>() != 3.0))
    throw InputError(f, f + " must be 2 or 3 (got " + show(*it) + ")");
  return static_cast<int>(it->get<double>());
}

void check_ordered(const Vec3& lo, const Vec3& hi, int dim, const std::string& min_field,
                   const std::string& max_field, bool strict) {
  for (int a = 0; a < dim; ++a) {
    if (strict ? hi[a] > lo[a] : hi[a] >= lo[a]) continue;
    const std::string f = item(max_field, a);
    throw InputError(f, f + " must be " + (strict ? "greater than " : "at least ") + item(min_field, a) +
                            " (got " + show(hi[a]) + " and " + show(lo[a]) + ")");
  }
}

std::unique_ptr<ExactGeometry> read_obstacle(const nlohmann::json& o, int dim, const fs::path& base_dir,
                                             const std::string& f) {
  if (!o.is_object()) throw InputError(f, f + " must be an object with a \"type\" (got " + show(o) + ")");
  const std::string type = string_value(require(o, "type", child(f, "type")), child(f, "type"));
  const char* expected = dim == 2 ? "rect, circle or polygon" : "box, sphere or mesh";
  const bool planar = type == "rect" || type == "circle" || type == "polygon";
  const bool solid = type == "box" || type == "sphere" || type == "mesh";
  if ((dim == 2 && solid) || (dim == 3 && planar))
    throw InputError(child(f, "type"), "obstacle type '" + type + "' in " + f + " needs a " +
                                           (dim == 2 ? "3" : "2") + "-D map (this map's dimension is " +
                                           std::to_string(dim) + "): expected " + expected);
  if (!planar && !solid)
    throw InputError(child(f, "type"), "unknown obstacle type '" + type + "' in " + f + ": expected " + expected);

  if (type == "rect" || type == "box") {
    const Vec3 lo = point(require(o, "min", child(f, "min")), child(f, "min"), dim);
    const Vec3 hi = point(require(o, "max", child(f, "max")), child(f, "max"), dim);
    check_ordered(lo, hi, dim, child(f, "min"), child(f, "max"), false);
    return std::make_unique<BoxObstacle>(dim, lo, hi);
  }
  if (type == "circle" || type == "sphere") {
    const Vec3 c = point(require(o, "center", child(f, "center")), child(f, "center"), dim);
    const double r = positive_number(require(o, "radius", child(f, "radius")), child(f, "radius"));
    return std::make_unique<BallObstacle>(dim, c, r);
  }
  if (type == "polygon") {
    const std::string pf = child(f, "points");
    const nlohmann::json& pts = require(o, "points", pf);
    if (!pts.is_array() || pts.size() < 3)
      throw InputError(pf, pf + " must be an array of at least 3 [x, y] points (got " + show(pts) + ")");
    std::vector<Eigen::Vector2d> v;
    for (std::size_t i = 0; i < pts.size(); ++i) v.push_back(point(pts[i], item(pf, i), 2).head<2>());
    return std::make_unique<PolygonObstacle>(std::move(v));
  }
  // mesh
  const std::string pf = child(f, "path");
  const std::string rel = string_value(require(o, "path", pf), pf);
  const fs::path path = base_dir / rel;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(pf, pf + ": mesh file '" + rel + "' not found (looked in " + folder_name(path.parent_path()) + ")");
  return std::make_unique<MeshObstacle>(read_mesh(path, pf));
}

std::size_t cells_of(const int n[3]) { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }

[[noreturn]] void too_many_cells(const std::string& field, const int n[3], int dim, double res) {
  std::string shape = std::to_string(n[0]) + "x" + std::to_string(n[1]);
  if (dim == 3) shape += "x" + std::to_string(n[2]);
  throw InputError(field, "the map's SDF grid at " + show(res) + " m would have " + shape + " = " +
                              std::to_string(cells_of(n)) + " cells, more than the limit of " +
                              std::to_string(kMaxGridCells) + "; use a coarser " + field +
                              " or smaller bounds");
}

// Cell counts for a grid over [lo, hi] plus the padding ring, computed in double so an
// absurd resolution cannot overflow an int.
bool layout_cells(const Vec3& lo, const Vec3& hi, int dim, double res, int n[3]) {
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double c = a < dim ? std::ceil((hi[a] - lo[a]) / res - 1e-9) + 2 * kPad : 1.0;
    total *= c;
    n[a] = c < 2e9 ? static_cast<int>(c) : 2'000'000'000;
  }
  return total <= static_cast<double>(kMaxGridCells);
}

// A grid over the bounds plus the padding ring.
SdfLayout layout_on_bounds(int dim, const Vec3& lo, const Vec3& hi, double res, const std::string& field) {
  SdfLayout L;
  L.dimension = dim;
  L.resolution = res;
  if (!layout_cells(lo, hi, dim, res, L.n)) too_many_cells(field, L.n, dim, res);
  L.origin = lo - Vec3::Constant(kPad * res);
  if (dim == 2) L.origin.z() = 0.0;
  return L;
}

// A grid over the bounds plus padding, on the occupancy image's own lattice: then the square
// EDT gives exact distances at its centres, which an unaligned grid could not have.
SdfLayout layout_on_image(const OccupancyGrid& g, const Vec3& lo, const Vec3& hi, const std::string& field) {
  const double res = g.resolution;
  const double i0 = std::floor((lo.x() - g.origin.x()) / res) - kPad;
  const double j0 = std::floor((lo.y() - g.origin.y()) / res) - kPad;
  const double i1 = std::ceil((hi.x() - g.origin.x()) / res) + kPad;
  const double j1 = std::ceil((hi.y() - g.origin.y()) / res) + kPad;
  SdfLayout L;
  L.dimension = 2;
  L.resolution = res;
  L.n[0] = static_cast<int>(std::min(i1 - i0, 2e9));
  L.n[1] = static_cast<int>(std::min(j1 - j0, 2e9));
  const bool far = std::abs(i0) > 1e9 || std::abs(j0) > 1e9;  // and then i0, j0 cannot be ints
  if (far || (i1 - i0) * (j1 - j0) > static_cast<double>(kMaxGridCells)) too_many_cells(field, L.n, 2, res);
  // The EDT runs over the union of this grid and the image (occupancy_signed_distance).
  const double uw = std::max(i1, double(g.nx)) - std::min(i0, 0.0);
  const double uh = std::max(j1, double(g.ny)) - std::min(j0, 0.0);
  if (uw * uh > static_cast<double>(kMaxGridCells))
    throw InputError(field, field + " and the occupancy image lie so far apart that together they span " +
                                std::to_string(static_cast<long long>(uw * uh)) + " cells, more than the limit of " +
                                std::to_string(kMaxGridCells) + "; check the image's origin and the bounds");
  L.origin = Vec3(g.origin.x() + i0 * res, g.origin.y() + j0 * res, 0.0);
  return L;
}

// The occupancy map's exact signed distance at the layout's centres; refuses a map whose
// bounds hold no free cell of the image.
std::vector<double> occupancy_layer_on(const OccupancyGrid& g, const SdfLayout& L, const Vec3& lo,
                                       const Vec3& hi, const std::string& no_free_message,
                                       const std::string& field) {
  const int i0 = static_cast<int>(std::lround((L.origin.x() - g.origin.x()) / g.resolution));
  const int j0 = static_cast<int>(std::lround((L.origin.y() - g.origin.y()) / g.resolution));
  std::vector<double> layer = occupancy_signed_distance(g, i0, j0, L.n[0], L.n[1]);
  for (int j = 0; j < L.n[1]; ++j)
    for (int i = 0; i < L.n[0]; ++i) {
      const double x = L.origin.x() + (i + 0.5) * L.resolution, y = L.origin.y() + (j + 0.5) * L.resolution;
      if (layer[static_cast<std::size_t>(j) * L.n[0] + i] > 0 && x > lo.x() && x < hi.x() && y > lo.y() && y < hi.y())
        return layer;
    }
  throw InputError(field, no_free_message);
}

}  // namespace

double auto_sdf_resolution(int dim, const Vec3& size) {
  const double target = static_cast<double>(dim == 2 ? kAutoGridCells2d : kAutoGridCells3d);
  double volume = 1.0;
  for (int a = 0; a < dim; ++a) volume *= size[a];
  // 2.5 cm in the plane resolves the paper maps' narrowest gaps; 5 cm keeps 3-D grids small.
  double res = std::max(dim == 2 ? 0.025 : 0.05, std::pow(volume / target, 1.0 / dim));
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < dim; ++a) cells *= std::ceil(size[a] / res) + 2 * kPad;
    if (cells <= target) return res;
    res *= 1.02;
  }
}

World load_vector_map(const nlohmann::json& map, const fs::path& base_dir, const std::string& prefix,
                      const std::string& default_name, double max_work) {
  const std::string mf = prefix.empty() ? "map" : prefix;
  if (!map.is_object())
    throw InputError(mf, mf + " must be a vector map object or the name of a map file (got " + show(map) + ")");
  const int dim = read_dimension(map, prefix);

  const std::string bf = child(prefix, "bounds");
  const nlohmann::json& bounds = require(map, "bounds", bf);
  if (!bounds.is_object()) throw InputError(bf, bf + " must be an object {\"min\": [...], \"max\": [...]}");
  const Vec3 lo = point(require(bounds, "min", child(bf, "min")), child(bf, "min"), dim);
  const Vec3 hi = point(require(bounds, "max", child(bf, "max")), child(bf, "max"), dim);
  check_ordered(lo, hi, dim, child(bf, "min"), child(bf, "max"), true);
  for (int a = 0; a < dim; ++a)
    if (hi[a] - lo[a] > 1e6)
      throw InputError(bf, bf + " spans more than 1000 km along axis " + std::to_string(a) +
                               ": check the units (metres)");

  std::string name = default_name;
  if (auto it = map.find("name"); it != map.end()) name = string_value(*it, child(prefix, "name"));

  std::vector<std::unique_ptr<ExactGeometry>> sources;
  sources.push_back(std::make_unique<BoundsWalls>(dim, lo, hi));
  if (auto it = map.find("obstacles"); it != map.end()) {
    const std::string of = child(prefix, "obstacles");
    if (!it->is_array()) throw InputError(of, of + " must be an array (got " + show(*it) + ")");
    for (std::size_t i = 0; i < it->size(); ++i)
      sources.push_back(read_obstacle((*it)[i], dim, base_dir, item(of, i)));
  }

  SdfLayout L;
  std::vector<double> occupancy_layer;
  const OccupancyGeometry* occupancy = nullptr;
  const std::string rf = child(prefix, "sdf_resolution");
  const auto res_it = map.find("sdf_resolution");
  if (auto it = map.find("occupancy"); it != map.end()) {
    const std::string of = child(prefix, "occupancy");
    if (dim != 2) throw InputError(of, of + " is only supported in 2-D maps");
    if (res_it != map.end())
      throw InputError(rf, rf + " cannot be combined with " + of +
                               ": the grid follows the occupancy image's resolution");
    // A file name (FORMATS.md) or the cells themselves (inline_occupancy.hpp).
    std::string what = "the inline occupancy";
    std::unique_ptr<OccupancyGeometry> geom;
    if (it->is_object()) {
      geom = std::make_unique<OccupancyGeometry>(occupancy_grid_from_json(*it, of));
    } else {
      const std::string rel = string_value(*it, of);
      what = "'" + rel + "'";
      geom = std::make_unique<OccupancyGeometry>(load_occupancy_grid(base_dir / rel, of));
    }
    L = layout_on_image(geom->grid(), lo, hi, bf);
    occupancy_layer = occupancy_layer_on(geom->grid(), L, lo, hi, of + ": no free cell of " + what + " lies inside " + bf, of);
    occupancy = geom.get();
    sources.push_back(std::move(geom));
  } else {
    const double res = res_it != map.end() ? positive_number(*res_it, rf) : auto_sdf_resolution(dim, hi - lo);
    L = layout_on_bounds(dim, lo, hi, res, rf);
  }

  std::vector<const ExactGeometry*> obstacles;
  for (std::size_t s = 1; s < sources.size(); ++s)
    if (sources[s].get() != occupancy) obstacles.push_back(sources[s].get());
  const double band = std::max(dim == 2 ? 2.0 : 1.0, 4.0 * L.resolution);
  if (max_work > 0.0) {
    const double work = sdf_build_work(L, obstacles, band);
    if (work > max_work) {
      char text[200];
      std::snprintf(text, sizeof text,
                    " would take %.3g distance evaluations to build, more than the %.3g this server allows: use fewer or "
                    "smaller obstacles, or a coarser sdf_resolution",
                    work, max_work);
      throw InputError(child(prefix, "obstacles"), mf + text);
    }
  }
  auto sdf = build_sdf(L, *sources[0], obstacles, occupancy ? &occupancy_layer : nullptr, band);
  Aabb extent{lo, hi};
  return World(dim, extent, std::move(sources), std::move(sdf), name);
}

}  // namespace bowc
