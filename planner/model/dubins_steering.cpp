#include "model/dubins_steering.hpp"

#include <algorithm>
#include <cmath>

#include "model/model_base.hpp"

namespace bowc {

std::optional<DubinsPath> DubinsSteering::path(const State& from, const State& to, double* radius) const {
  const Vec3 a(from[0], from[1], from[2]), b(to[0], to[1], to[2]);
  const double tight = std::min(spec_.left_radius, spec_.right_radius), wide = std::max(spec_.left_radius, spec_.right_radius);
  if (tight < wide) {
    const char other = spec_.left_radius < spec_.right_radius ? 'R' : 'L';
    auto p = dubins_shortest(a, b, tight);
    if (p && p->total <= spec_.max_path && std::find(p->types.begin(), p->types.end(), other) == p->types.end()) {
      *radius = tight;
      return p;
    }
  }
  *radius = wide;
  auto p = dubins_shortest(a, b, wide);
  if (!p || p->total > spec_.max_path) return std::nullopt;
  return p;
}

double DubinsSteering::least_score(const State& from, const State& to) const {
  // A Dubins path is no shorter than the straight line, and its arcs turn at least the change
  // of heading, at arc_speed; the rest of the way is at the faster speed at best.
  const double d = std::hypot(to[0] - from[0], to[1] - from[1]);
  const double arcs = std::abs(wrap_angle(to[2] - from[2])) * std::min(spec_.left_radius, spec_.right_radius);
  return arcs / spec_.arc_speed + std::max(0.0, d - arcs) / std::max(spec_.arc_speed, spec_.straight_speed);
}

double DubinsSteering::score(const State& from, const State& to) const {
  double radius;
  const auto p = path(from, to, &radius);
  if (!p) return -1.0;
  double t = 0.0;
  for (int i = 0; i < 3; ++i)
    t += p->lengths[static_cast<std::size_t>(i)] / (p->types[static_cast<std::size_t>(i)] == 'S' ? spec_.straight_speed : spec_.arc_speed);
  return t;
}

std::vector<ControlSegment> DubinsSteering::first_guess(const State& from, const State& to) const {
  double radius;
  const auto p = path(from, to, &radius);
  if (!p) return {};
  Control lo = model_.control_lower(), hi = model_.control_upper();
  lo[0] = std::max(lo[0], spec_.min_speed);
  std::vector<ControlSegment> segments;
  for (int i = 0; i < 3; ++i) {
    const double len = p->lengths[static_cast<std::size_t>(i)];
    if (len < 1e-9) continue;
    const double k = dubins_curvature(p->types[static_cast<std::size_t>(i)], radius);
    const double speed = k == 0.0 ? spec_.straight_speed : spec_.arc_speed;
    const double dt = model_.dt();
    const int n = std::max(1, static_cast<int>(std::lround(len / (speed * dt))));
    const Control u = spec_.control(len / (n * dt), k);
    for (int j = 0; j < spec_.pieces; ++j) segments.push_back({n * (j + 1) / spec_.pieces - n * j / spec_.pieces, u, lo, hi});
  }
  // At least as many controls as state components: halve the longest piece until so.
  std::erase_if(segments, [](const ControlSegment& c) { return c.steps == 0; });
  while (!segments.empty() && static_cast<int>(segments.size()) * model_.control_dim() < model_.state_dim()) {
    auto longest = std::max_element(segments.begin(), segments.end(), [](const auto& a, const auto& b) { return a.steps < b.steps; });
    if (longest->steps < 2) break;
    ControlSegment half = *longest;
    half.steps = longest->steps / 2;
    longest->steps -= half.steps;
    segments.insert(longest, half);
  }
  return segments;
}

std::vector<State> DubinsSteering::preview(const State& from, const State& to) const {
  std::vector<State> states;
  const std::vector<ControlSegment> segments = first_guess(from, to);
  if (segments.empty()) return states;
  states.push_back(from);
  for (const auto& s : segments) {
    const Control u = s.u.cwiseMax(s.lo).cwiseMin(s.hi);
    for (int k = 0; k < s.steps; ++k) states.push_back(model_.step(states.back(), u));
  }
  return states;
}

std::optional<Bridge> DubinsSteering::steer(const State& from, const State& to, BridgeCounters& counters) const {
  std::vector<ControlSegment> segments = first_guess(from, to);
  if (segments.empty()) {
    ++counters.attempts;
    return std::nullopt;
  }
  return shoot_segments(model_, from, to, std::move(segments), counters);
}

}  // namespace bowc
