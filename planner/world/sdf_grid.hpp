#pragma once
// A regular 2-D or 3-D grid of floats holding the signed distance at cell centres.
//
// The stored value never exceeds the exact signed distance at the centre (it is rounded
// DOWN when narrowed to float), so sd(c) - |p - c| is a lower bound of sd(p) for any p:
// the signed distance is 1-Lipschitz. That single subtraction is the whole fast path of
// World::clearance, which is why lookup() is inline, branch-light and allocation-free.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "util/types.hpp"

namespace bowc {

// Narrow a signed distance to float without ever rounding up. The extra nanometre absorbs
// the double rounding of cell-centre coordinates, which differ by ~1e-15 m between the code
// that fills the grid and the code that reads it.
inline float sdf_round_down(double sd) {
  constexpr double kSlack = 1e-9;
  const double v = sd - kSlack;
  if (v >= static_cast<double>(std::numeric_limits<float>::max()))
    return std::numeric_limits<float>::max();
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

class SdfGrid {
 public:
  // The value read at a point: the nearest cell's stored distance and the point's distance
  // from that cell's centre. value - distance is the conservative clearance.
  struct Probe {
    float value;
    double distance;
  };

  // dims[2] must be 1 when dimension == 2. origin is the outer corner of cell (0, 0, 0).
  // Every cell starts at `initial` (already a lower bound, e.g. +band or -inf).
  SdfGrid(int dimension, const Vec3& origin, double resolution, int nx, int ny, int nz,
          float initial = std::numeric_limits<float>::max());

  int dimension() const { return dimension_; }
  double resolution() const { return res_; }
  const Vec3& origin() const { return origin_; }
  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t cell_count() const { return data_.size(); }

  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  // The one formula for a centre: filling and reading must agree to the last bit.
  double centre_x(int i) const { return origin_.x() + (i + 0.5) * res_; }
  double centre_y(int j) const { return origin_.y() + (j + 0.5) * res_; }
  double centre_z(int k) const { return dimension_ == 2 ? 0.0 : origin_.z() + (k + 0.5) * res_; }
  Vec3 centre(int i, int j, int k) const { return {centre_x(i), centre_y(j), centre_z(k)}; }

  float value(int i, int j, int k) const { return data_[index(i, j, k)]; }
  float value(std::size_t idx) const { return data_[idx]; }
  // Store an exact signed distance (rounded down); lower an existing value only.
  void set(std::size_t idx, double exact_sd) { data_[idx] = sdf_round_down(exact_sd); }
  void lower_to(std::size_t idx, double exact_sd) {
    data_[idx] = std::min(data_[idx], sdf_round_down(exact_sd));
  }
  const float* data() const { return data_.data(); }

  // Cells whose value is >= cap() hold a lower bound only (the far field of a vector map,
  // see sdf_builder.hpp); below it they hold the exact distance rounded down.
  float cap() const { return cap_; }
  void set_cap(float cap) { cap_ = cap; }

  // Points outside the grid read the nearest border cell: the bound stays valid (it holds
  // for any cell centre) and, the border being obstacle, negative.
  Probe probe(const Vec3& p) const {
    const double fx = std::min(std::max(0.0, (p.x() - origin_.x()) * inv_res_), last_[0]);
    const double fy = std::min(std::max(0.0, (p.y() - origin_.y()) * inv_res_), last_[1]);
    const int i = static_cast<int>(fx);
    const int j = static_cast<int>(fy);
    const double dx = p.x() - centre_x(i);
    const double dy = p.y() - centre_y(j);
    if (dimension_ == 2) {
      return {data_[static_cast<std::size_t>(j) * n_[0] + i], std::sqrt(dx * dx + dy * dy)};
    }
    const double fz = std::min(std::max(0.0, (p.z() - origin_.z()) * inv_res_), last_[2]);
    const int k = static_cast<int>(fz);
    const double dz = p.z() - centre_z(k);
    return {data_[index(i, j, k)], std::sqrt(dx * dx + dy * dy + dz * dz)};
  }

  // Conservative signed distance at p (never above the exact value).
  double lookup(const Vec3& p) const {
    const Probe pr = probe(p);
    return static_cast<double>(pr.value) - pr.distance;
  }

 private:
  int dimension_;
  Vec3 origin_;
  double res_;
  double inv_res_;
  int n_[3];
  double last_[3];  // n - 1 per axis, as double, for the clamp
  float cap_ = std::numeric_limits<float>::infinity();
  std::vector<float> data_;
};

}  // namespace bowc
