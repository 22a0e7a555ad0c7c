#include "io/inline_occupancy.hpp"

#include <cmath>

#include "util/input_error.hpp"
#include "io/map_fields.hpp"
#include "world/map_limits.hpp"

namespace bowc {
namespace {

using namespace map_fields;

int cell_count(const nlohmann::json& o, const std::string& key, const std::string& field) {
  const std::string f = child(field, key);
  const nlohmann::json& j = require(o, key, f);
  const double v = j.is_number() ? j.get<double>() : -1.0;
  if (!(v >= 1.0) || v != std::floor(v) || v > 1e8)
    throw InputError(f, f + " must be a whole number of cells, at least 1 (got " + show(j) + ")");
  return static_cast<int>(v);
}

}  // namespace

OccupancyGrid occupancy_grid_from_json(const nlohmann::json& o, const std::string& field) {
  if (!o.is_object())
    throw InputError(field, field + " must be an object {resolution, origin, width, height, runs} (got " + show(o) + ")");
  const double resolution = positive_number(require(o, "resolution", child(field, "resolution")), child(field, "resolution"));
  const std::string of = child(field, "origin");
  const nlohmann::json& origin = require(o, "origin", of);
  if (!origin.is_array() || (origin.size() != 2 && origin.size() != 3))
    throw InputError(of, of + " must be [x, y] or [x, y, 0] (got " + show(origin) + ")");
  const Vec3 corner = point(origin, of, static_cast<int>(origin.size()));
  if (corner.z() != 0.0) throw InputError(item(of, 2), item(of, 2) + " (yaw) must be 0: rotated occupancy maps are not supported");
  const int width = cell_count(o, "width", field), height = cell_count(o, "height", field);
  const double padded = (width + 2.0) * (height + 2.0);
  if (padded > static_cast<double>(kMaxGridCells))
    throw InputError(field, field + " is too large: " + std::to_string(static_cast<long long>(padded)) +
                                " cells with padding, more than " + std::to_string(kMaxGridCells));

  OccupancyGrid g;
  g.nx = width + 2;
  g.ny = height + 2;
  g.resolution = resolution;
  g.origin = Vec3(corner.x() - resolution, corner.y() - resolution, 0.0);
  g.occupied_cells.assign(static_cast<std::size_t>(padded), 1);

  const std::string rf = child(field, "runs");
  const nlohmann::json& runs = require(o, "runs", rf);
  if (!runs.is_array()) throw InputError(rf, rf + " must be an array of cell counts (got " + show(runs) + ")");
  const long long total = static_cast<long long>(width) * height;
  long long at = 0, free_cells = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const nlohmann::json& r = runs[k];
    const double v = r.is_number() ? r.get<double>() : -1.0;
    if (!(v >= 0.0) || v != std::floor(v))
      throw InputError(item(rf, k), item(rf, k) + " must be a whole number of cells, at least 0 (got " + show(r) + ")");
    const long long n = static_cast<long long>(std::min(v, 9e15));
    if (n > total - at)
      throw InputError(rf, rf + " covers more than the " + std::to_string(total) + " cells of " + std::to_string(width) +
                               " x " + std::to_string(height) + " (run " + std::to_string(k) + " ends past the last cell)");
    const bool occupied = k % 2 == 1;
    for (long long c = at; c < at + n; ++c) {
      const long long row = c / width, col = c % width;
      const long long j = height - row;  // row 0 is the top; padded row j = 0 is the bottom ring
      g.occupied_cells[static_cast<std::size_t>(j * g.nx + col + 1)] = occupied ? 1 : 0;
    }
    if (!occupied) free_cells += n;
    at += n;
  }
  if (at != total)
    throw InputError(rf, rf + " covers " + std::to_string(at) + " of the " + std::to_string(total) + " cells of " +
                             std::to_string(width) + " x " + std::to_string(height) + "; the runs must add up to width x height");
  if (free_cells == 0) throw InputError(rf, field + " has no free cell");
  return g;
}

nlohmann::json occupancy_grid_to_json(const OccupancyGrid& g) {
  const int width = g.nx - 2, height = g.ny - 2;
  nlohmann::json runs = nlohmann::json::array();
  bool occupied = false;
  long long n = 0;
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const bool o = g.occupied(col + 1, height - row);
      if (o == occupied) { ++n; continue; }
      runs.push_back(n);
      occupied = o;
      n = 1;
    }
  runs.push_back(n);
  return {{"resolution", g.resolution},
          {"origin", {g.origin.x() + g.resolution, g.origin.y() + g.resolution}},
          {"width", width},
          {"height", height},
          {"runs", std::move(runs)}};
}

}  // namespace bowc
