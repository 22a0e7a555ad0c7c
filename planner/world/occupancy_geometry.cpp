#include "world/occupancy_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/square_edt.hpp"

namespace bowc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double square_distance_sq(const OccupancyGrid& g, long long i, long long j, double px, double py) {
  const double res = g.resolution;
  const double x0 = g.origin.x() + static_cast<double>(i) * res;
  const double y0 = g.origin.y() + static_cast<double>(j) * res;
  const double dx = std::max({x0 - px, 0.0, px - (x0 + res)});
  const double dy = std::max({y0 - py, 0.0, py - (y0 + res)});
  return dx * dx + dy * dy;
}

}  // namespace

Aabb OccupancyGrid::image_extent() const {
  Aabb box;
  box.min = Vec3(origin.x() + resolution, origin.y() + resolution, 0.0);
  box.max = Vec3(origin.x() + (nx - 1) * resolution, origin.y() + (ny - 1) * resolution, 0.0);
  return box;
}

OccupancyGeometry::OccupancyGeometry(OccupancyGrid grid) : grid_(std::move(grid)) {
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      if (grid_.occupied(i, j)) continue;
      if (grid_.occupied(i - 1, j) || grid_.occupied(i + 1, j) || grid_.occupied(i, j - 1) ||
          grid_.occupied(i, j + 1))
        free_border_.push_back(j * grid_.nx + i);
    }
}

Aabb OccupancyGeometry::bounds() const {
  Aabb box;
  box.min = Vec3::Constant(-kInf);
  box.max = Vec3::Constant(kInf);
  return box;
}

double OccupancyGeometry::signed_distance(const Vec3& p) const {
  const double px = p.x(), py = p.y();
  if (std::isnan(px) || std::isnan(py)) return std::numeric_limits<double>::quiet_NaN();
  const double res = grid_.resolution;
  const double fx = std::floor((px - grid_.origin.x()) / res);
  const double fy = std::floor((py - grid_.origin.y()) / res);
  if (!(fx >= 0 && fy >= 0 && fx < grid_.nx && fy < grid_.ny)) return far_signed_distance(p);
  const int ci = static_cast<int>(fx), cj = static_cast<int>(fy);
  const int nx = grid_.nx, ny = grid_.ny;
  const std::uint8_t* occ = grid_.occupied_cells.data();
  // Inside an occupied square we look for the nearest free one, and vice versa.
  const std::uint8_t sought = occ[static_cast<std::size_t>(cj) * nx + ci] ? 0 : 1;
  double best2 = kInf;
  auto test = [&](int i, int j) {
    if (occ[static_cast<std::size_t>(j) * nx + i] != sought) return;
    best2 = std::min(best2, square_distance_sq(grid_, i, j, px, py));
  };
  const int kmax = std::max(nx, ny);
  for (int k = 0; k <= kmax; ++k) {
    const int j_lo = std::max(cj - k, 0), j_hi = std::min(cj + k, ny - 1);
    const int i_lo = std::max(ci - k, 0), i_hi = std::min(ci + k, nx - 1);
    for (int j = j_lo; j <= j_hi; ++j) {
      if (j == cj - k || j == cj + k) {
        for (int i = i_lo; i <= i_hi; ++i) test(i, j);
      } else {
        if (ci - k >= 0) test(ci - k, j);
        if (ci + k < nx) test(ci + k, j);
      }
    }
    // Cells of ring k + 1 and beyond are more than k cells away from p's cell. The factor
    // below 1 covers p sitting within rounding of its cell's edge.
    const double lower = k * res * (1.0 - 1e-12);
    if (best2 <= lower * lower) break;
  }
  const double d = std::sqrt(best2);
  return sought ? d : -d;
}

double OccupancyGeometry::far_signed_distance(const Vec3& p) const {
  double best2 = kInf;
  for (int idx : free_border_)
    best2 = std::min(best2, square_distance_sq(grid_, idx % grid_.nx, idx / grid_.nx, p.x(), p.y()));
  return -std::sqrt(best2);
}

std::vector<double> occupancy_signed_distance(const OccupancyGrid& grid, int i0, int j0, int nx,
                                              int ny) {
  const int ua = std::min(i0, 0), ub = std::min(j0, 0);
  const int uw = std::max(i0 + nx, grid.nx) - ua;
  const int uh = std::max(j0 + ny, grid.ny) - ub;
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(uw) * uh);
  for (int b = 0; b < uh; ++b)
    for (int a = 0; a < uw; ++a)
      occ[static_cast<std::size_t>(b) * uw + a] = grid.occupied(ua + a, ub + b) ? 1 : 0;
  const std::vector<double> to_occupied = square_edt(occ, uw, uh);
  for (auto& c : occ) c = !c;
  const std::vector<double> to_free = square_edt(occ, uw, uh);  // occ now marks free cells
  std::vector<double> out(static_cast<std::size_t>(nx) * ny);
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) {
      const std::size_t u = static_cast<std::size_t>(j0 + b - ub) * uw + (i0 + a - ua);
      out[static_cast<std::size_t>(b) * nx + a] =
          occ[u] ? grid.resolution * std::sqrt(to_occupied[u]) : -grid.resolution * std::sqrt(to_free[u]);
    }
  return out;
}

}  // namespace bowc
