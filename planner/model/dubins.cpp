#include "model/dubins.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace bowc {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
double mod2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}
double wrap(double a) { return std::remainder(a, kTwoPi); }
}  // namespace

Vec3 arc_advance(const Vec3& q, double k, double len) {
  if (std::abs(k) < 1e-12) return Vec3(q[0] + len * std::cos(q[2]), q[1] + len * std::sin(q[2]), q[2]);
  const double th = q[2] + k * len;
  return Vec3(q[0] + (std::sin(th) - std::sin(q[2])) / k, q[1] + (std::cos(q[2]) - std::cos(th)) / k, th);
}

double dubins_curvature(char type, double radius) { return type == 'L' ? 1.0 / radius : type == 'R' ? -1.0 / radius : 0.0; }

Vec3 dubins_end(const Vec3& from_pose, const DubinsPath& path, double radius) {
  Vec3 q = from_pose;
  for (int i = 0; i < 3; ++i)
    q = arc_advance(q, dubins_curvature(path.types[static_cast<std::size_t>(i)], radius), path.lengths[static_cast<std::size_t>(i)]);
  return q;
}

std::optional<DubinsPath> dubins_shortest(const Vec3& q0, const Vec3& q1, double radius) {
  const double dx = q1[0] - q0[0], dy = q1[1] - q0[1];
  const double d = std::hypot(dx, dy) / radius;
  const double phi = d > 1e-12 ? std::atan2(dy, dx) : 0.0;
  const double alpha = mod2pi(q0[2] - phi), beta = mod2pi(q1[2] - phi);
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  // Up to six words; the shortest that ends where it should is the answer.
  std::array<DubinsPath, 6> words;
  int count = 0;
  auto consider = [&](const char* types, double t, double p, double q) {
    DubinsPath& w = words[static_cast<std::size_t>(count++)];
    w.types = {types[0], types[1], types[2]};
    w.lengths = {t * radius, p * radius, q * radius};
    w.total = w.lengths[0] + w.lengths[1] + w.lengths[2];
  };
  double tmp = 2.0 + d * d - 2.0 * (ca * cb + sa * sb - d * (sa - sb));
  if (tmp >= 0) {  // LSL
    const double th = std::atan2(cb - ca, d + sa - sb);
    consider("LSL", mod2pi(-alpha + th), std::sqrt(tmp), mod2pi(beta - th));
  }
  tmp = 2.0 + d * d - 2.0 * (ca * cb + sa * sb - d * (sb - sa));
  if (tmp >= 0) {  // RSR
    const double th = std::atan2(ca - cb, d - sa + sb);
    consider("RSR", mod2pi(alpha - th), std::sqrt(tmp), mod2pi(-beta + th));
  }
  tmp = d * d - 2.0 + 2.0 * (ca * cb + sa * sb - d * (sa + sb));
  if (tmp >= 0) {  // RSL
    const double p = std::sqrt(tmp);
    const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    consider("RSL", mod2pi(alpha - th), p, mod2pi(beta - th));
  }
  tmp = -2.0 + d * d + 2.0 * (ca * cb + sa * sb + d * (sa + sb));
  if (tmp >= 0) {  // LSR
    const double p = std::sqrt(tmp);
    const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    consider("LSR", mod2pi(-alpha + th), p, mod2pi(-beta + th));
  }
  tmp = 0.125 * (6.0 - d * d + 2.0 * (ca * cb + sa * sb + d * (sa - sb)));
  if (std::abs(tmp) <= 1.0) {  // RLR
    const double p = kTwoPi - std::acos(tmp);
    const double th = std::atan2(ca - cb, d - sa + sb);
    const double t = mod2pi(alpha - th + 0.5 * p);
    consider("RLR", t, p, mod2pi(alpha - beta - t + p));
  }
  tmp = 0.125 * (6.0 - d * d + 2.0 * (ca * cb + sa * sb - d * (sa - sb)));
  if (std::abs(tmp) <= 1.0) {  // LRL
    const double p = kTwoPi - std::acos(tmp);
    const double th = std::atan2(-ca + cb, d + sa - sb);
    const double t = mod2pi(-alpha + th + 0.5 * p);
    consider("LRL", t, p, mod2pi(beta - alpha - t + p));
  }
  // The word formulas are checked against the geometry, shortest first (ties in the order
  // above): the first that ends where it should is kept, and the longer ones are not
  // integrated at all.
  std::array<int, 6> order{};
  for (int i = 0; i < count; ++i) {
    int k = i;
    while (k > 0 && words[static_cast<std::size_t>(order[static_cast<std::size_t>(k - 1)])].total >
                        words[static_cast<std::size_t>(i)].total) {
      order[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k - 1)];
      --k;
    }
    order[static_cast<std::size_t>(k)] = i;
  }
  for (int i = 0; i < count; ++i) {
    const DubinsPath& w = words[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    const Vec3 e = dubins_end(q0, w, radius);
    if (std::hypot(e[0] - q1[0], e[1] - q1[1]) > 1e-6 * std::max(1.0, radius) || std::abs(wrap(e[2] - q1[2])) > 1e-6) continue;
    return w;
  }
  return std::nullopt;
}

}  // namespace bowc
