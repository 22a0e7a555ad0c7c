#include "search/bridge_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

namespace bowc {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

using Residual = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;
constexpr int kMaxUnknowns = 8 * kMaxControlDim;
using Unknowns = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxUnknowns, 1>;
using Jac = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStateDim, kMaxUnknowns>;
using Normal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxUnknowns, kMaxUnknowns>;

struct Shooter {
  const MotionModel& m;
  const State& from;
  const State& to;
  int steps, blocks, cdim;
  BridgeCounters& counters;

  Control control_at(const Unknowns& z, int k) const {
    const int b = std::min(blocks - 1, k * blocks / steps);
    return m.control_from_unit(z.segment(b * cdim, cdim));
  }
  State end(const Unknowns& z) const {
    State s = from;
    for (int k = 0; k < steps; ++k) s = m.step(s, control_at(z, k));
    counters.steps += steps;
    return s;
  }
  Residual residual(const Unknowns& z) const {
    const State e = end(z);
    Residual r = e - to;
    r[m.heading_index()] = wrap(e[m.heading_index()] - to[m.heading_index()]);
    return r;
  }
};

}  // namespace

std::optional<Bridge> solve_bridge(const MotionModel& model, const State& from, const State& to, int steps,
                                   const BridgeOptions& opt, BridgeCounters& counters) {
  ++counters.attempts;
  const int cdim = model.control_dim();
  const int blocks = std::clamp(opt.blocks, 1, std::min(8, steps));
  const int nz = blocks * cdim;
  Shooter sh{model, from, to, steps, blocks, cdim, counters};

  // Seed: hold the start's velocities in the first half, the target's in the second.
  Unknowns z(nz);
  const Control zf = model.unit_from_control(model.hold_control(from));
  const Control zt = model.unit_from_control(model.hold_control(to));
  for (int b = 0; b < blocks; ++b) {
    const double t = blocks == 1 ? 0.5 : static_cast<double>(b) / (blocks - 1);
    z.segment(b * cdim, cdim) = ((1.0 - t) * zf + t * zt).cwiseMax(0.0).cwiseMin(1.0);
  }
  Residual r = sh.residual(z);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  const int n = model.state_dim();
  Jac J(n, nz);
  for (int it = 0; it < opt.max_iterations && r.cwiseAbs().maxCoeff() > opt.tolerance; ++it) {
    for (int j = 0; j < nz; ++j) {
      Unknowns zp = z;
      // Step inward at the cube's faces so the difference stays inside the domain.
      const double h = zp[j] > 0.5 ? -1e-6 : 1e-6;
      zp[j] += h;
      J.col(j) = (sh.residual(zp) - r) / h;
    }
    const Normal JtJ = J.transpose() * J;
    const Unknowns g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Normal A = JtJ;
      A.diagonal().array() += lambda * (1.0 + JtJ.diagonal().array());
      const Unknowns dz = A.ldlt().solve(-g);
      const Unknowns zn = (z + dz).cwiseMax(0.0).cwiseMin(1.0);
      const Residual rn = sh.residual(zn);
      if (rn.allFinite() && rn.squaredNorm() < cost) {
        z = zn;
        r = rn;
        cost = rn.squaredNorm();
        lambda = std::max(1e-9, lambda / 4.0);
        improved = true;
      } else {
        lambda *= 8.0;
      }
    }
    if (!improved) break;
    // Converging solves reach 1e-7 within a few iterations of getting close; one still far
    // off after a dozen is a pair no short bridge joins, and giving up early is what keeps
    // failed attempts cheap.
    if (it >= 12 && r.cwiseAbs().maxCoeff() > 1e-2) break;
  }
  const double err = r.cwiseAbs().maxCoeff();
  if (!(err <= opt.tolerance)) return std::nullopt;
  Bridge b;
  b.error = err;
  b.states.push_back(from);
  for (int k = 0; k < steps; ++k) {
    b.controls.push_back(sh.control_at(z, k));
    b.states.push_back(model.step(b.states.back(), b.controls.back()));
  }
  b.error = state_distance(model, b.states.back(), to);
  if (!(b.error <= opt.tolerance)) return std::nullopt;
  ++counters.solved;
  return b;
}

std::optional<Bridge> solve_bridge_auto(const MotionModel& model, const State& from, const State& to,
                                        const BridgeOptions& opt, BridgeCounters& counters) {
  const double d = (model.position(to) - model.position(from)).norm();
  double vf = 0.0, vt = 0.0;
  for (int i : model.velocity_indices()) {
    if (i == model.heading_index()) continue;
    vf += from[i] * from[i];
    vt += to[i] * to[i];
  }
  // For the unicycle/bicycle the first velocity component is the speed; the quadrotor's
  // translational ones come first too. Yaw rate and steering add a little; harmless here.
  // A model without a speed in its state (Dynobench's kinematic ones) is taken at three
  // quarters of its top speed.
  const double v = model.velocity_indices().empty() ? std::max(0.1, 0.75 * model.capabilities().max_speed)
                                                    : std::max(0.1, 0.5 * (std::sqrt(vf) + std::sqrt(vt)));
  const int n0 = std::clamp(static_cast<int>(std::lround(d / v / model.dt())), 3, 40);
  // A horizon near d / v leaves a lagged model no time to match the velocities as well: the
  // quadrotor's (tau = 0.5 s) needs some 8 lags (docs/MEASUREMENTS.md, "What connecting
  // costs"); the unicycle's lag (0.1 s) settles within its speed-based horizons.
  const int settle = static_cast<int>(std::lround(opt.settle_lags * model.velocity_lag_s() / model.dt()));
  if (settle > n0) {
    BridgeOptions o = opt;
    o.blocks = opt.settle_blocks;
    for (int n : {settle, settle * 5 / 4}) {
      if (auto b = solve_bridge(model, from, to, n, o, counters)) return b;
    }
    return std::nullopt;
  }
  for (int n : {n0, std::max(3, n0 * 2 / 3), std::min(50, n0 * 3 / 2 + 1)}) {
    if (auto b = solve_bridge(model, from, to, n, opt, counters)) return b;
  }
  return std::nullopt;
}

}  // namespace bowc
