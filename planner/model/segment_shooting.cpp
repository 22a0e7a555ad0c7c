#include "model/segment_shooting.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bowc {

namespace {

// The end state of the segments from `start`, from segment `first` on, and (when given) the
// state at each segment's start.
State roll(const MotionModel& m, const State& start, const std::vector<ControlSegment>& seg, std::size_t first,
           std::vector<State>* starts) {
  State s = start;
  for (std::size_t i = first; i < seg.size(); ++i) {
    if (starts) (*starts)[i] = s;
    s = m.steps(s, seg[i].u, seg[i].steps);
  }
  return s;
}

// to - from in every component, angles the short way round.
Eigen::VectorXd difference(const MotionModel& m, const State& to, const State& from) {
  Eigen::VectorXd d = to - from;
  for (int i = 0; i < d.size(); ++i)
    if (m.is_angle(i)) d[i] = std::remainder(d[i], 2.0 * std::numbers::pi);
  return d;
}

// Newton converges in a few iterations when it will at all; pairs still this far off after
// this many rarely do, and each iteration costs a rollout per control (the car's bridges
// were most of its planning time before this cut).
constexpr int kMaxIterations = 20;
constexpr int kStallCheck = 8;
constexpr double kStallError = 1e-3;

}  // namespace

std::optional<Bridge> shoot_segments(const MotionModel& m, const State& from, const State& to,
                                     std::vector<ControlSegment> seg, BridgeCounters& counters) {
  ++counters.attempts;
  const int n = m.state_dim(), cd = m.control_dim();
  const int np = static_cast<int>(seg.size()) * cd;
  long steps_per_roll = 0;
  for (auto& s : seg) {
    const Control margin = 0.02 * (s.hi - s.lo);
    s.u = s.u.cwiseMax(s.lo + margin).cwiseMin(s.hi - margin);
    steps_per_roll += s.steps;
  }
  if (np < n || steps_per_roll == 0) return std::nullopt;

  std::vector<State> starts(seg.size());
  Eigen::MatrixXd J(n, np);
  Eigen::VectorXd room(np), dp(np);
  bool converged = false;
  for (int it = 0; it < kMaxIterations; ++it) {
    const State end = roll(m, from, seg, 0, &starts);
    counters.steps += steps_per_roll;
    const Eigen::VectorXd r = difference(m, to, end);
    const double err = r.cwiseAbs().maxCoeff();
    if (err < 1e-11) {
      converged = true;
      break;
    }
    if (it == kStallCheck && err > kStallError) return std::nullopt;  // far off still: rarely converges
    for (std::size_t i = 0; i < seg.size(); ++i)
      for (int c = 0; c < cd; ++c) {
        const int j = static_cast<int>(i) * cd + c;
        const double range = seg[i].hi[c] - seg[i].lo[c];
        room[j] = std::min(seg[i].u[c] - seg[i].lo[c], seg[i].hi[c] - seg[i].u[c]) / range;
        const double h = 1e-7 * range, keep = seg[i].u[c];
        seg[i].u[c] = keep + h;
        const State e = roll(m, starts[i], seg, i, nullptr);
        for (std::size_t k = i; k < seg.size(); ++k) counters.steps += seg[k].steps;
        seg[i].u[c] = keep;
        J.col(j) = difference(m, e, end) / h;
      }
    const Eigen::MatrixXd JD = J * room.asDiagonal();
    const Eigen::MatrixXd A = JD * JD.transpose();
    Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-14)) return std::nullopt;
    dp = room.asDiagonal() * (JD.transpose() * ldlt.solve(r));
    double alpha = 1.0;
    for (std::size_t i = 0; i < seg.size(); ++i)
      for (int c = 0; c < cd; ++c) {
        const double d = dp[static_cast<int>(i) * cd + c];
        if (d > 0.0) alpha = std::min(alpha, 0.9 * (seg[i].hi[c] - seg[i].u[c]) / d);
        if (d < 0.0) alpha = std::min(alpha, 0.9 * (seg[i].lo[c] - seg[i].u[c]) / d);
      }
    for (std::size_t i = 0; i < seg.size(); ++i) seg[i].u += alpha * dp.segment(static_cast<int>(i) * cd, cd);
  }
  if (!converged) return std::nullopt;

  Bridge b;
  b.states.reserve(static_cast<std::size_t>(steps_per_roll) + 1);
  b.states.push_back(from);
  for (const auto& s : seg)
    for (int k = 0; k < s.steps; ++k) {
      if (!m.control_within_bounds(s.u, 0.0)) return std::nullopt;
      b.controls.push_back(s.u);
      b.states.push_back(m.step(b.states.back(), s.u));
      if (!m.state_limit_violation(b.states.back(), 1e-9).empty()) return std::nullopt;
    }
  counters.steps += steps_per_roll;
  b.error = state_distance(m, b.states.back(), to);
  if (!(b.error <= 1e-9)) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
