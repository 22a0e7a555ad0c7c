#include "model/motion_model.hpp"

#include <cmath>

#include <Eigen/LU>

namespace bowc {

namespace {
using Jacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStateDim, kMaxStateDim>;
}

std::optional<StepBackResult> MotionModel::step_back(const State& s1, const Control& u,
                                                     double tol) const {
  const int n = state_dim();
  // Initial guess: one explicit Euler step of the reversed ODE, s1 - (step(s1) - s1).
  State s0 = s1 - (step(s1, u) - s1);
  Jacobian J(n, n);
  double residual = 0.0;
  for (int iter = 0; iter < 20; ++iter) {
    const State g = step(s0, u) - s1;
    residual = g.cwiseAbs().maxCoeff();
    if (residual <= tol) return StepBackResult{s0, residual};
    // Central differences: the RK4 map is piecewise smooth (saturations), and a central
    // difference straddles a kink less often than a one-sided one of the same accuracy.
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(s0[j]));
      State sp = s0, sm = s0;
      sp[j] += h;
      sm[j] -= h;
      J.col(j) = (step(sp, u) - step(sm, u)) / (2.0 * h);
    }
    Eigen::PartialPivLU<Jacobian> lu(J);
    if (!(std::abs(lu.determinant()) > 1e-12)) return std::nullopt;
    const State delta = lu.solve(g);
    if (!delta.allFinite()) return std::nullopt;
    s0 -= delta;
  }
  const State g = step(s0, u) - s1;
  residual = g.cwiseAbs().maxCoeff();
  if (residual <= tol) return StepBackResult{s0, residual};
  return std::nullopt;
}

std::optional<MotionModel::ReverseStep> MotionModel::reverse_step(const State& s1,
                                                                  const Control& command) const {
  auto back = step_back(s1, command);
  if (!back || !state_limit_violation(back->state, 1e-12).empty()) return std::nullopt;
  return ReverseStep{back->state, command};
}

bool MotionModel::control_within_bounds(const Control& u, double tol) const {
  if (u.size() != control_dim() || !u.allFinite()) return false;
  const Control lo = control_lower(), hi = control_upper();
  for (int i = 0; i < u.size(); ++i)
    if (u[i] < lo[i] - tol || u[i] > hi[i] + tol) return false;
  return true;
}

Control MotionModel::control_from_unit(const Control& z) const {
  const Control lo = control_lower(), hi = control_upper();
  return lo + (hi - lo).cwiseProduct(z);
}

Control MotionModel::unit_from_control(const Control& u) const {
  const Control lo = control_lower(), hi = control_upper();
  return (u - lo).cwiseQuotient(hi - lo);
}

Control MotionModel::sample_unit(Rng& rng) const {
  Control z(control_dim());
  for (int d = 0; d < z.size(); ++d) z[d] = rng.uniform();
  return z;
}

bool MotionModel::is_angle(int i) const {
  if (i == heading_index()) return true;
  for (int a : other_angle_indices())
    if (a == i) return true;
  return false;
}

std::vector<std::vector<int>> MotionModel::distance_groups() const {
  std::vector<std::vector<int>> g(1);
  for (int i = 0; i < position_dim(); ++i) g[0].push_back(i);
  g.push_back({heading_index()});
  for (int i : other_angle_indices()) g.push_back({i});
  for (int i : velocity_indices()) g.push_back({i});
  return g;
}

State MotionModel::rest_state(std::span<const double> pose) const {
  State s = State::Zero(state_dim());
  for (int i = 0; i < position_dim(); ++i) s[i] = pose[i];
  s[heading_index()] = pose[position_dim()];
  return s;
}


}  // namespace bowc
