#include "metrics/feasibility.hpp"

#include <cmath>
#include <numbers>

#include "core/robot_checks.hpp"
#include "model/steering.hpp"

namespace bowc {

namespace {
double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0) a += two_pi;
  return a - std::numbers::pi;
}
}  // namespace

FeasibilityReport check_feasibility(const Problem& problem, const Trajectory& t,
                                    const FeasibilityOptions& opt) {
  FeasibilityReport r;
  const MotionModel& m = *problem.model;
  auto fail = [&](std::string why) { r.reasons.push_back(std::move(why)); };

  if (opt.check_solved && !t.solved) fail("not solved");
  if (!t.model.empty() && t.model != m.name())
    fail("trajectory model '" + t.model + "' is not the problem's '" + std::string(m.name()) + "'");
  if (std::abs(t.dt - m.dt()) > 1e-12) fail("dt is " + std::to_string(t.dt) + ", not the model's " + std::to_string(m.dt()));
  if (t.states.size() < 2) {
    fail("a trajectory needs at least two states");
    return r;
  }
  if (t.controls.size() + 1 != t.states.size()) {
    fail("there must be one control fewer than states");
    return r;
  }
  for (const auto& s : t.states)
    if (s.size() != m.state_dim() || !s.allFinite()) {
      fail("a state is malformed or not finite");
      return r;
    }
  int out_of_bounds = 0;
  for (const auto& u : t.controls)
    if (!m.control_within_bounds(u, opt.limit_tol)) ++out_of_bounds;
  if (out_of_bounds) fail(std::to_string(out_of_bounds) + " controls outside their bounds");

  const State start = problem.start_state();
  const State& s0 = t.states.front();
  const int h = m.heading_index();
  if (problem.start_full) {
    if (state_distance(m, s0, start) > 1e-9) fail("first state is not the start");
  } else {
    if ((m.position(s0) - m.position(start)).norm() > 1e-9 || std::abs(wrap_angle(s0[h] - start[h])) > 1e-9)
      fail("first state is not the start");
    for (int i : m.velocity_indices())
      if (std::abs(s0[i]) > 1e-12) {
        fail("first state is not at rest");
        break;
      }
  }

  // Each step is judged from the returned state, as the Python checker does.
  std::size_t worst_at = 0;
  for (std::size_t k = 0; k < t.controls.size(); ++k) {
    if (t.controls[k].size() != m.control_dim()) {
      fail("a control has the wrong size");
      return r;
    }
    const double e = state_distance(m, m.step(t.states[k], t.controls[k]), t.states[k + 1]);
    if (e > r.max_replay_error) {
      r.max_replay_error = e;
      worst_at = k + 1;
    }
  }
  if (r.max_replay_error > opt.replay_tol)
    fail("states are not the model's integration of the controls: off by " +
         std::to_string(r.max_replay_error) + " at state " + std::to_string(worst_at));

  for (std::size_t k = 0; k < t.states.size(); ++k)
    if (auto v = m.state_limit_violation(t.states[k], opt.limit_tol); !v.empty()) {
      fail(v + " at state " + std::to_string(k));
      break;
    }

  if (problem.goal_state) {
    const double d = weighted_distance(m, problem.goal_state->weights, t.states.back(), problem.goal_state->state);
    if (!(d <= problem.goal_state->tolerance))
      fail("last state is " + std::to_string(d) + " from the goal state (weighted), more than its tolerance " +
           std::to_string(problem.goal_state->tolerance));
  } else if ((m.position(t.states.back()) - problem.goal).norm() > problem.goal_radius + 1e-12) {
    fail("last state is outside the goal region");
  }

  for (std::size_t k = 0; k + 1 < t.states.size(); ++k)
    if (!robot_motion_free(problem, t.states[k], t.states[k + 1], problem.robot_radius)) {
      fail("collision between states " + std::to_string(k) + " and " + std::to_string(k + 1));
      break;
    }
  r.ok = r.reasons.empty();
  return r;
}

}  // namespace bowc
