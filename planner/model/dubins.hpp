#pragma once
// Forward-only Dubins paths (Dubins 1957): the shortest path between two poses (x, y,
// heading) made of at most three arcs of one turning radius and straights. Geometry only;
// each steering function that follows one turns it into its model's own steps.
#include <array>
#include <optional>

#include "util/types.hpp"

namespace bowc {

// Three segments of type 'L' (left arc), 'S' (straight) or 'R' (right arc), lengths in m.
struct DubinsPath {
  std::array<char, 3> types{};
  std::array<double, 3> lengths{};
  double total = 0.0;
};

std::optional<DubinsPath> dubins_shortest(const Vec3& from_pose, const Vec3& to_pose, double radius);
// The exact end pose of a Dubins path.
Vec3 dubins_end(const Vec3& from_pose, const DubinsPath& path, double radius);
// A segment type's signed curvature (1/m; 0 for a straight).
double dubins_curvature(char type, double radius);
// The pose after a segment of signed curvature k (0: straight) and length len (m).
Vec3 arc_advance(const Vec3& pose, double k, double len);

}  // namespace bowc
