#include "search/bow_window.hpp"

#include <algorithm>
#include <cmath>

namespace bowc {

namespace {
// Extensions stop at the state closest to the target, but never before this many steps.
constexpr int kMinCommitSteps = 5;
SeArdKernel kernel_for(int m, double length_scale) { return SeArdKernel::isotropic(m, length_scale, 1.0); }
// The room a window's start needs to aim: aim_room turning radii at top speed, for a robot
// that moves along its heading (a holonomic one needs none).
double aim_room(const BowParams& p, const ModelCapabilities& c) {
  return c.holonomic || c.max_turn_rate <= 0.0 ? 0.0 : p.aim_room * c.max_speed / c.max_turn_rate;
}
}  // namespace

BowWindow::BowWindow(const Problem& problem, const BowParams& params, Direction direction, double radius)
    : problem_(problem),
      params_(params),
      direction_(direction),
      radius_(radius),
      window_steps_(std::clamp(static_cast<int>(std::lround(params.window_s / problem.model->dt())), 1, kMaxWindowSteps)),
      commit_steps_(std::clamp(static_cast<int>(std::lround(params.commit() / problem.model->dt())), 1, kMaxWindowSteps)),
      required_steps_(std::min(window_steps_, commit_steps_ + static_cast<int>(std::lround(params.lookahead_s / problem.model->dt())))),
      m_(problem.model->control_dim()),
      reach_speed_(problem.model->capabilities().max_speed),
      aim_room_(aim_room(params, problem.model->capabilities())),
      reward_gp_(kernel_for(problem.model->control_dim(), params.length_scale), 1e-6),
      constraint_gp_(kernel_for(problem.model->control_dim(), params.length_scale), 1e-6),
      rollouts_(static_cast<std::size_t>(params.initial_samples + params.bo_samples), Rollout(window_steps_)),
      zs_(static_cast<std::size_t>(params.initial_samples + params.bo_samples)) {}

Control BowWindow::maximise_acquisition(Rng& rng, const ConstrainedEi& acq, WindowStats& stats) const {
  Control best(m_), z(m_);
  double best_a = -1.0;
  auto consider = [&](const Control& x) {
    // Both GPs are fed the same controls in the same order (run()), so they share one solve.
    const auto [pr, pc] = reward_gp_.predict_shared(constraint_gp_, x);
    const double a = acq(pr, pc);
    stats.gp_evaluations += 2;
    if (a > best_a) {
      best_a = a;
      best = x;
    }
  };
  for (int i = 0; i < params_.acquisition_candidates; ++i) {
    for (int d = 0; d < m_; ++d) z[d] = rng.uniform();
    consider(z);
  }
  // Local refinement: shrinking Gaussian perturbations of the incumbent.
  double sigma = 0.1;
  for (int i = 0; i < params_.acquisition_refine; ++i) {
    const Control c = best;
    for (int d = 0; d < m_; ++d) z[d] = std::clamp(c[d] + sigma * rng.normal(), 0.0, 1.0);
    consider(z);
    sigma = std::max(0.01, sigma * 0.9);
  }
  return best;
}

WindowResult BowWindow::run(const State& from, const Vec3& target, Rng& rng, WindowStats& stats,
                            PlanObserver* observer, int worker, double arrival_radius, const CostToGo* field) {
  const MotionModel& model = *problem_.model;
  ++stats.windows;
  reward_gp_.clear();
  constraint_gp_.clear();
  const Vec3 origin = model.position(from);
  const double d0 = field ? field->at(origin) : (origin - target).norm();
  // Rewards are progress toward the target over the window's reach, so they sit in [-1, 1]
  // whatever the map's scale, and the unit signal variance of the kernel fits them.
  const double reach = std::max(0.05, reach_speed_ * params_.window_s);
  ConstrainedEi acq;
  WindowResult res;
  double best_reward = -1e300;
  const int total = params_.initial_samples + params_.bo_samples;
  const bool watch = observer && observer->wants_windows() && observer->take_window(worker);
  WindowEvent ev;
  // A guided window tries the model's aimed control first (aim_first).
  const bool backward = direction_ == Direction::Backward;
  std::optional<Control> aimed;
  if (params_.aim_first && field && problem_.world->clearance(origin) - radius_ >= aim_room_)
    aimed = model.aim_unit(from, target, backward);
  for (int i = 0; i < total; ++i) {
    Control& z = zs_[static_cast<std::size_t>(i)];
    if (i == 0 && aimed) {
      z = *aimed;
    } else if (i < params_.initial_samples || reward_gp_.size() == 0) {
      z = model.sample_unit(rng);
    } else {
      z = maximise_acquisition(rng, acq, stats);
    }
    Rollout& r = rollouts_[static_cast<std::size_t>(i)];
    roll_out(problem_, direction_, from, z, window_steps_, required_steps_, radius_, target, r, stats.rollout, field);
    const double reward = (d0 - r.cut_distance) / reach;
    const double c = std::clamp(r.min_margin, -params_.clearance_cap, params_.clearance_cap) / params_.clearance_cap;
    const bool feasible = !r.collided && r.min_margin >= 0.0 && r.cut >= 1;
    reward_gp_.add(z, reward);
    constraint_gp_.add(z, c);
    if (feasible && reward > best_reward) {
      best_reward = reward;
      res.chosen = i;
      acq.best_feasible_reward = reward;
      acq.has_feasible = true;
    }
    if (watch) {
      WindowCandidateEvent ce;
      ce.z = z;
      ce.control = r.steps > 0 ? r.controls[0] : model.window_control(from, z, backward);
      ce.reward = reward;
      ce.margin = r.min_margin;
      ce.feasible = feasible;
      ce.from_acquisition = i >= params_.initial_samples;
      ce.aimed = i == 0 && aimed.has_value();
      for (int k = 0; k <= r.steps; ++k) ce.rollout.push_back(model.position(r.states[static_cast<std::size_t>(k)]));
      ev.candidates.push_back(std::move(ce));
    }
    // Free and gaining enough: the optimisation would only refine what is already good.
    if (i == 0 && aimed && feasible && reward >= params_.aim_accept) {
      ++stats.aimed_commits;
      break;
    }
  }
  if (res.chosen >= 0) {
    res.ok = true;
    const Rollout& best = rollouts_[static_cast<std::size_t>(res.chosen)];
    // Up to the state closest to the target, as in the reference implementation, but never
    // fewer than kMinCommitSteps: one-step stubs wherever the tree passes a target abeam
    // would otherwise stay nearest to it and win every later window.
    res.commit = best.cut_distance <= arrival_radius ? best.cut : std::min({commit_steps_, best.steps, std::max(best.cut, kMinCommitSteps)});
  }
  if (watch) {
    ev.worker = worker;
    ev.direction = direction_;
    ev.from = origin;
    ev.target = target;
    ev.chosen = res.chosen;
    if (observer->wants_window_grid()) {
      const Control at = res.chosen >= 0 ? zs_[static_cast<std::size_t>(res.chosen)] : Control::Constant(m_, 0.5);
      fill_grid(ev, acq, at, observer->window_grid_size(), stats);
    }
    observer->on_window(ev);
  }
  return res;
}

void BowWindow::fill_grid(WindowEvent& ev, const ConstrainedEi& acq, const Control& at, int size,
                          WindowStats& stats) const {
  WindowGrid& g = ev.grid;
  g.dim_x = 0;
  g.dim_y = m_ > 1 ? 1 : 0;
  g.size = size;
  const auto n = static_cast<std::size_t>(size * size);
  g.reward_mean.resize(n);
  g.reward_sigma.resize(n);
  g.p_feasible.resize(n);
  g.acquisition.resize(n);
  Control z = at;
  for (int iy = 0; iy < size; ++iy)
    for (int ix = 0; ix < size; ++ix) {
      z[g.dim_x] = (ix + 0.5) / size;
      if (g.dim_y != g.dim_x) z[g.dim_y] = (iy + 0.5) / size;
      const auto [pr, pc] = reward_gp_.predict_shared(constraint_gp_, z);
      stats.gp_evaluations += 2;
      const auto k = static_cast<std::size_t>(iy * size + ix);
      g.reward_mean[k] = static_cast<float>(pr.mean);
      g.reward_sigma[k] = static_cast<float>(pr.sigma());
      g.p_feasible[k] = static_cast<float>(probability_feasible(pc));
      g.acquisition[k] = static_cast<float>(acq(pr, pc));
    }
}

}  // namespace bowc
