#pragma once
// How far a car's state is from a point it steers at, for choosing window starts and for
// judging whether a window made progress (search/bowconnect.cpp). A car cannot turn in
// place, so distance alone misjudges both: a node facing away from the point is farther
// than it looks, and a window that turns it round is progress even before it gets nearer.
#include <cmath>
#include <numbers>

#include "util/types.hpp"

namespace bowc {

// distance + turn * bearing error: a crude Dubins length (turn: a length per radian, e.g.
// a weight times the minimum turning radius; 0 gives the plain distance). state[heading]
// is the car's heading; d is |point - position|, which callers scanning a tree already
// hold. A backward tree's nodes move in reverse time, so for them facing away from the
// point is what costs nothing. Never less than d.
inline double car_approach_cost(const State& state, int heading, const Vec3& position, const Vec3& point, double d,
                                double turn, bool backward) {
  if (d < 1e-9) return d;
  const double bearing = std::atan2(point[1] - position[1], point[0] - position[0]);
  const double error = std::remainder(bearing - state[heading] - (backward ? std::numbers::pi : 0.0),
                                      2.0 * std::numbers::pi);
  return d + turn * std::abs(error);
}

}  // namespace bowc
