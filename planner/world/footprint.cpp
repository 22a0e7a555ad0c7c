#include "world/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "world/conservative_advance.hpp"

namespace bowc {

namespace {
// Discs along a rectangle's length overshoot its long sides by at most this (m).
constexpr double kSideOvershoot = 0.005;

double angle_diff(double from, double to) { return std::remainder(to - from, 2.0 * std::numbers::pi); }
}  // namespace

Footprint::Footprint(std::vector<Part> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw std::invalid_argument("a footprint needs at least one rectangle");
  if (parts_.size() > kMaxParts) throw std::invalid_argument("a footprint has at most 4 rectangles");
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const Part& p = parts_[i];
    if (!(p.length > 0.0) || !(p.width > 0.0) || !std::isfinite(p.length) || !std::isfinite(p.width))
      throw std::invalid_argument("a footprint's rectangles need a positive length and width");
    // n discs of radius r = hypot(L / 2n, W / 2) over n equal slices of the length.
    const double w2 = 0.5 * p.width;
    const double slice = std::sqrt((w2 + kSideOvershoot) * (w2 + kSideOvershoot) - w2 * w2);
    const int n = std::max(1, static_cast<int>(std::ceil(p.length / (2.0 * slice))));
    const double half_slice = p.length / (2.0 * n);
    for (int k = 0; k < n; ++k)
      cover_.push_back({i, p.offset - 0.5 * p.length + (2 * k + 1) * half_slice, std::hypot(half_slice, w2)});
    // About square slices: discs that overshoot the sides by a fifth of the width, but in a
    // corridor with that much room far fewer queries (2 against 7 for Dynobench's 0.5 x
    // 0.25 m car), and the fine cover and the exact check after them are the slow part.
    // A part too thin for fewer discs keeps its fine ones: the coarse cover covers every part.
    const int m = std::min(n, std::max(1, static_cast<int>(std::lround(p.length / p.width))));
    const double half_coarse = p.length / (2.0 * m);  // half_slice when m == n
    for (int k = 0; k < m; ++k)
      coarse_.push_back({i, p.offset - 0.5 * p.length + (2 * k + 1) * half_coarse, std::hypot(half_coarse, w2)});
    bounding_ = std::max(bounding_, std::abs(p.offset) + std::hypot(0.5 * p.length, 0.5 * p.width));
  }
  if (coarse_.size() == cover_.size()) coarse_.clear();  // no coarser than the fine one: skip it
}

OrientedBox Footprint::box(std::size_t part, const State& s) const { return posed_box(part, s).box; }

PosedBox Footprint::posed_box(std::size_t part, const State& s) const {
  const Part& p = parts_[part];
  const double a = s[p.angle_index];
  const Eigen::Vector2d axis(std::cos(a), std::sin(a));
  return {{Eigen::Vector2d(s[0] + p.offset * axis[0], s[1] + p.offset * axis[1]), a, 0.5 * p.length, 0.5 * p.width}, axis};
}

double Footprint::inscribed_radius() const {
  const Part& p = parts_.front();
  return std::max(0.0, std::min(0.5 * p.length - std::abs(p.offset), 0.5 * p.width));
}

Vec3 Footprint::disc_centre(const Disc& d, const State& s, const double* cos_sin) const {
  return Vec3(s[0] + d.along * cos_sin[2 * d.part], s[1] + d.along * cos_sin[2 * d.part + 1], 0.0);
}

void Footprint::part_angles(const State& s, double* cos_sin) const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const double a = s[parts_[i].angle_index];
    cos_sin[2 * i] = std::cos(a);
    cos_sin[2 * i + 1] = std::sin(a);
  }
}

double Footprint::clearance_exact(const World& w, const State& s) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const double d = w.box_clearance_exact(posed_box(i, s));
    if (std::isnan(d)) return d;  // (std::min would drop it)
    best = std::min(best, d);
  }
  return best;
}

bool Footprint::state_free(const World& w, const State& s) const {
  if (!s.allFinite()) return false;
  const Vec3 centre(s[0], s[1], 0.0);
  if (w.point_free(centre, bounding_)) return true;  // the disc holding every part is free
  double cs[2 * kMaxParts];
  part_angles(s, cs);
  for (const auto* cover : {&coarse_, &cover_}) {
    if (cover->empty()) continue;
    bool covered = true;
    for (const Disc& d : *cover) covered = covered && w.point_free(disc_centre(d, s, cs), d.radius);
    if (covered) return true;
  }
  return clearance_exact(w, s) >= World::kContactMargin;  // NaN (the world cannot say) is not free
}

bool Footprint::cover_free(const World& w, const std::vector<Disc>& cover, const State& a, const State& b,
                           const double* ca, const double* cb, const double* dth) const {
  for (const Disc& d : cover) {
    const double t = dth[d.part];
    if (!w.motion_free(disc_centre(d, a, ca), disc_centre(d, b, cb), d.radius + std::abs(d.along) * t * t / 8.0)) return false;
  }
  return true;
}

bool Footprint::motion_free(const World& w, const State& a, const State& b) const {
  if (!a.allFinite() || !b.allFinite()) return false;
  // The disc that holds every part at any angle, swept along the chord that (x, y) follows:
  // one query where there is room (the footprint at each interpolated state lies inside it).
  if (w.motion_free(Vec3(a[0], a[1], 0.0), Vec3(b[0], b[1], 0.0), bounding_)) return true;
  // The cover, swept: a disc's centre moves on an arc of the interpolation, within
  // |along| (1 - cos(dtheta / 2)) <= |along| dtheta^2 / 8 of the chord between its ends.
  double ca[2 * kMaxParts], cb[2 * kMaxParts], dth[kMaxParts];
  part_angles(a, ca);
  part_angles(b, cb);
  for (std::size_t i = 0; i < parts_.size(); ++i) dth[i] = angle_diff(a[parts_[i].angle_index], b[parts_[i].angle_index]);
  if ((!coarse_.empty() && cover_free(w, coarse_, a, b, ca, cb, dth)) || cover_free(w, cover_, a, b, ca, cb, dth)) return true;
  // Exact, by conservative advancement: no point of the footprint moves faster (per unit of
  // the interpolation) than the reference point plus the farthest corner's turn.
  double speed = std::hypot(b[0] - a[0], b[1] - a[1]);
  double turn = 0.0;
  for (const Part& p : parts_)
    turn = std::max(turn, (std::abs(p.offset) + std::hypot(0.5 * p.length, 0.5 * p.width)) *
                              std::abs(angle_diff(a[p.angle_index], b[p.angle_index])));
  speed += turn;
  State s = a;
  const auto clearance_at = [&](double t) {
    for (int i = 0; i < 2; ++i) s[i] = a[i] + t * (b[i] - a[i]);
    for (const Part& p : parts_) s[p.angle_index] = a[p.angle_index] + t * angle_diff(a[p.angle_index], b[p.angle_index]);
    return clearance_exact(w, s);
  };
  // (A footprint that does not move is decided by its one state.)
  const auto reach = [speed](double margin) { return speed > 0.0 ? margin / speed : std::numeric_limits<double>::infinity(); };
  return advance_from_both_ends(1.0, World::kContactMargin, clearance_at, reach);
}

}  // namespace bowc
