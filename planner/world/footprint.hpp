#pragma once
// A robot's footprint as rectangles posed by its state: a car's body centred on (x, y) and
// turned by its heading, a trailer's behind the hitch and turned by its own angle
// (Dynobench's systems). The disc robots of our own problems need none of this (a radius).
//
// Checks are conservative, as World's are: the one disc that holds the whole footprint first
// (one query where there is room), then covers of discs through the distance grid (fast, but
// they overshoot the rectangle's sides and ends), a coarse one and then a fine one, then,
// where the world can say (World::box_clearance_exact: boxes and walls), the exact distance
// of each rectangle; where it cannot, the fine cover's answer stands. Each accepts only what
// is free.
#include <vector>

#include "util/types.hpp"
#include "world/oriented_box.hpp"
#include "world/world.hpp"

namespace bowc {

class Footprint {
 public:
  struct Part {
    int angle_index = 2;  // the state component that turns this rectangle
    double offset = 0.0;  // its centre lies this far from (x, y) along that angle (a trailer: minus the hitch)
    double length = 0.0, width = 0.0;
  };
  static constexpr std::size_t kMaxParts = 4;  // checks keep each part's angle on the stack
  // Throws std::invalid_argument for no parts, more than kMaxParts, or a size that is not positive.
  explicit Footprint(std::vector<Part> parts);

  const std::vector<Part>& parts() const { return parts_; }
  OrientedBox box(std::size_t part, const State& s) const;
  // The largest disc around (x, y) inside the first part: what a guidance field may inflate by.
  double inscribed_radius() const;
  // A disc around (x, y) that holds every part at any angle (read per rollout: kept).
  double bounding_radius() const { return bounding_; }

  // Exact signed distance from the footprint at s to the world, or NaN where it cannot say.
  double clearance_exact(const World& w, const State& s) const;
  bool state_free(const World& w, const State& s) const;
  // Free all along the straight interpolation of position and angles from a to b (angles by
  // their shorter way round). No tunnelling: every advance is bounded by the clearance.
  bool motion_free(const World& w, const State& a, const State& b) const;

 private:
  struct Disc {
    std::size_t part;
    double along;  // from (x, y) along the part's angle
    double radius;
  };
  PosedBox posed_box(std::size_t part, const State& s) const;  // box() with its axes and corners
  // cos_sin: each part's angle's cosine and sine at s (part_angles), computed once per state.
  Vec3 disc_centre(const Disc& d, const State& s, const double* cos_sin) const;
  void part_angles(const State& s, double* cos_sin) const;
  // Whether every disc of `cover` swept from a to b is free (the arc's bulge added).
  bool cover_free(const World& w, const std::vector<Disc>& cover, const State& a, const State& b, const double* ca,
                  const double* cb, const double* dth) const;
  std::vector<Part> parts_;
  std::vector<Disc> coarse_;  // about length / width discs a part, each round its slice (none: the fine ones suffice)
  std::vector<Disc> cover_;   // enough discs a part to overshoot its sides by 5 mm at most
  double bounding_ = 0.0;
};

}  // namespace bowc
