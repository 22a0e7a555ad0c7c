#include "baselines/ompl_space.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "core/robot_checks.hpp"
#include "util/rng.hpp"

namespace bowc {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a;
}

State read_state(const ob::State* s, int n) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, n);
}
void write_state(const State& x, ob::State* s) {
  double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < x.size(); ++i) v[i] = x[i];
}
Control read_control(const oc::Control* c, int m) {
  const double* v = c->as<oc::RealVectorControlSpace::ControlType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, m);
}

// Each sampler gets its own stream, derived from the request seed and the order in which
// OMPL allocates samplers (deterministic for a given planner).
std::uint32_t next_seed(std::uint64_t seed, std::shared_ptr<std::uint64_t> counter) {
  const std::uint64_t k = (*counter)++;
  Rng r = Rng::for_worker(seed, static_cast<int>(k) + 1000);
  return static_cast<std::uint32_t>(r.next() >> 32) | 1u;
}

class ModelStateSpace final : public ob::RealVectorStateSpace {
 public:
  ModelStateSpace(const MotionModel& m, double heading_weight)
      : ob::RealVectorStateSpace(m.state_dim()), heading_(m.heading_index()), w_(heading_weight) {}

  double distance(const ob::State* a, const ob::State* b) const override {
    const double* x = a->as<StateType>()->values;
    const double* y = b->as<StateType>()->values;
    double d2 = 0.0;
    for (unsigned i = 0; i < getDimension(); ++i) {
      const double d = static_cast<int>(i) == heading_ ? w_ * wrap_angle(x[i] - y[i]) : x[i] - y[i];
      d2 += d * d;
    }
    return std::sqrt(d2);
  }
  // The heading is an angle: any value is in bounds. Wrapping (never clamping) keeps a state
  // the model's own state.
  void enforceBounds(ob::State* s) const override {
    double* v = s->as<StateType>()->values;
    v[heading_] = wrap_angle(v[heading_]);
    const auto& b = getBounds();
    for (unsigned i = 0; i < getDimension(); ++i)
      if (static_cast<int>(i) != heading_) v[i] = std::min(std::max(v[i], b.low[i]), b.high[i]);
  }
  bool satisfiesBounds(const ob::State* s) const override {
    const double* v = s->as<StateType>()->values;
    const auto& b = getBounds();
    for (unsigned i = 0; i < getDimension(); ++i)
      if (static_cast<int>(i) != heading_ && (v[i] < b.low[i] - 1e-9 || v[i] > b.high[i] + 1e-9)) return false;
    return true;
  }

 private:
  int heading_;
  double w_;
};

class SeededStateSampler final : public ob::RealVectorStateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space), centre_(space->allocState()) {
    rng_.setLocalSeed(seed);
  }
  ~SeededStateSampler() override { space_->freeState(centre_); }
  // OMPL samples near tree states, which hold unwrapped headings (and limits met to 1e-9);
  // its box sampler asserts the centre lies in the box, so bring a copy inside first.
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    space_->copyState(centre_, near);
    space_->enforceBounds(centre_);
    ob::RealVectorStateSampler::sampleUniformNear(state, centre_, distance);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    space_->copyState(centre_, mean);
    space_->enforceBounds(centre_);
    ob::RealVectorStateSampler::sampleGaussian(state, centre_, stdDev);
  }

 private:
  ob::State* centre_;
};

class ModelControlSampler final : public oc::ControlSampler {
 public:
  ModelControlSampler(const oc::ControlSpace* space, const MotionModel& m, std::uint32_t seed)
      : oc::ControlSampler(space), model_(m) {
    rng_.setLocalSeed(seed);
  }
  void sample(oc::Control* c) override {
    Control z(model_.control_dim());
    for (int i = 0; i < z.size(); ++i) z[i] = rng_.uniform01();
    const Control u = model_.control_from_unit(z);
    double* v = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    for (int i = 0; i < u.size(); ++i) v[i] = u[i];
  }

 private:
  const MotionModel& model_;
};

class ModelPropagator final : public oc::StatePropagator {
 public:
  ModelPropagator(oc::SpaceInformation* si, const Problem& p, std::shared_ptr<OmplCounters> c)
      : oc::StatePropagator(si), p_(p), counters_(std::move(c)) {}

  // A step whose swept disc touches an obstacle yields a NaN state, which the validity
  // checker refuses: that is how the swept check reaches OMPL's propagateWhileValid.
  void propagate(const ob::State* from, const oc::Control* control, double duration, ob::State* result) const override {
    const MotionModel& m = *p_.model;
    State s = read_state(from, m.state_dim());
    const Control u = read_control(control, m.control_dim());
    const long steps = std::lround(duration / m.dt());
    for (long k = 0; k < steps; ++k) {
      const State next = m.step(s, u);
      counters_->propagation_steps.fetch_add(1, std::memory_order_relaxed);
      if (!next.allFinite() || !robot_motion_free(p_, s, next, p_.robot_radius)) {
        s.setConstant(std::numeric_limits<double>::quiet_NaN());
        break;
      }
      s = next;
    }
    write_state(s, result);
  }

 private:
  const Problem& p_;
  std::shared_ptr<OmplCounters> counters_;
};

class ModelValidityChecker final : public ob::StateValidityChecker {
 public:
  ModelValidityChecker(const ob::SpaceInformationPtr& si, const Problem& p, std::shared_ptr<OmplCounters> c)
      : ob::StateValidityChecker(si), p_(p), counters_(std::move(c)) {}
  bool isValid(const ob::State* st) const override {
    counters_->validity_checks.fetch_add(1, std::memory_order_relaxed);
    const MotionModel& m = *p_.model;
    const State s = read_state(st, m.state_dim());
    if (!s.allFinite()) return false;
    if (!m.state_limit_violation(s, 1e-9).empty()) return false;
    return p_.footprint ? p_.footprint->state_free(*p_.world, s) : p_.world->point_free(m.position(s), p_.robot_radius);
  }

 private:
  const Problem& p_;
  std::shared_ptr<OmplCounters> counters_;
};

// KPIECE1, EST and PDST grow over a grid on a projection; the position is the projection
// the paper's environments are about (rooms, passages).
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, const Problem& p, int cells)
      : ob::ProjectionEvaluator(space), dim_(p.model->position_dim()), cells_(cells) {
    const Aabb& b = p.world->bounds();
    for (int i = 0; i < dim_; ++i) extent_[i] = b.max[i] - b.min[i];
  }
  unsigned int getDimension() const override { return static_cast<unsigned>(dim_); }
  void defaultCellSizes() override {
    cellSizes_.resize(dim_);
    for (int i = 0; i < dim_; ++i) cellSizes_[i] = extent_[i] / cells_;
  }
  void project(const ob::State* st, Eigen::Ref<Eigen::VectorXd> out) const override {
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < dim_; ++i) out[i] = v[i];
  }

 private:
  int dim_;
  int cells_;
  double extent_[3] = {1, 1, 1};
};

// The goal disc (2-D) or ball (3-D) on the position; any heading and velocity. A hair
// smaller than the problem's, so that OMPL's "reached" is ours after our own replay too. A
// goal that is a whole state (Dynobench's) is its weighted distance and tolerance instead.
class GoalBall final : public ob::GoalSampleableRegion {
 public:
  GoalBall(const ob::SpaceInformationPtr& si, const Problem& p, std::uint32_t seed)
      : ob::GoalSampleableRegion(si), p_(p) {
    setThreshold((p.goal_state ? p.goal_state->tolerance : p.goal_radius) - 1e-6);
    rng_.setLocalSeed(seed);
  }
  double distanceGoal(const ob::State* st) const override {
    const MotionModel& m = *p_.model;
    const State s = read_state(st, m.state_dim());
    if (p_.goal_state) return weighted_distance(m, p_.goal_state->weights, s, p_.goal_state->state);
    return (m.position(s) - p_.goal).norm();
  }
  void sampleGoal(ob::State* st) const override {
    const MotionModel& m = *p_.model;
    if (p_.goal_state) {
      write_state(p_.goal_state->state, st);
      return;
    }
    const int pd = m.position_dim();
    State s = State::Zero(m.state_dim());
    const auto [lo, hi] = m.velocity_box();
    for (int i : m.velocity_indices()) s[i] = rng_.uniformReal(lo[i], hi[i]);
    s[m.heading_index()] = rng_.uniformReal(-std::numbers::pi, std::numbers::pi);
    // Uniform in the ball by rejection from its cube.
    Vec3 d;
    do {
      d = Vec3(rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1), pd == 3 ? rng_.uniformReal(-1, 1) : 0.0);
    } while (d.squaredNorm() > 1.0);
    for (int i = 0; i < pd; ++i) s[i] = p_.goal[i] + threshold_ * d[i];
    write_state(s, st);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  const Problem& p_;
  mutable ompl::RNG rng_;
};

}  // namespace

OmplProblem make_ompl_problem(const Problem& problem, const OmplParams& params, std::uint64_t seed) {
  const MotionModel& m = *problem.model;
  auto counter = std::make_shared<std::uint64_t>(0);
  OmplProblem out;
  out.counters = std::make_shared<OmplCounters>();

  auto space = std::make_shared<ModelStateSpace>(m, params.heading_weight);
  ob::RealVectorBounds sb(m.state_dim());
  const Aabb& wb = problem.world->bounds();
  for (int i = 0; i < m.position_dim(); ++i) {
    sb.setLow(i, wb.min[i]);
    sb.setHigh(i, wb.max[i]);
  }
  sb.setLow(m.heading_index(), -std::numbers::pi);
  sb.setHigh(m.heading_index(), std::numbers::pi);
  const auto [vlo, vhi] = m.velocity_box();
  for (int i : m.velocity_indices()) {
    sb.setLow(i, vlo[i]);
    sb.setHigh(i, vhi[i]);
  }
  space->setBounds(sb);
  space->setStateSamplerAllocator([seed, counter](const ob::StateSpace* s) {
    return std::make_shared<SeededStateSampler>(s, next_seed(seed, counter));
  });
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), problem, params.projection_cells));

  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, m.control_dim());
  ob::RealVectorBounds cb(m.control_dim());
  const Control lo = m.control_lower(), hi = m.control_upper();
  for (int i = 0; i < m.control_dim(); ++i) {
    cb.setLow(i, lo[i]);
    cb.setHigh(i, hi[i]);
  }
  cspace->setBounds(cb);
  const MotionModel* model = problem.model.get();
  cspace->setControlSamplerAllocator([seed, counter, model](const oc::ControlSpace* cs) {
    return std::make_shared<ModelControlSampler>(cs, *model, next_seed(seed, counter));
  });

  out.si = std::make_shared<oc::SpaceInformation>(space, cspace);
  out.si->setStatePropagator(std::make_shared<ModelPropagator>(out.si.get(), problem, out.counters));
  out.si->setStateValidityChecker(std::make_shared<ModelValidityChecker>(out.si, problem, out.counters));
  out.si->setPropagationStepSize(model->dt());
  out.si->setMinMaxControlDuration(static_cast<unsigned>(params.min_control_steps),
                                   static_cast<unsigned>(params.max_control_steps));
  out.si->setup();

  out.pdef = std::make_shared<ob::ProblemDefinition>(out.si);
  ob::ScopedState<> start(space);
  write_state(problem.start_state(), start.get());
  out.pdef->addStartState(start);
  out.pdef->setGoal(std::make_shared<GoalBall>(out.si, problem, next_seed(seed, counter)));
  return out;
}

std::vector<Control> per_step_controls(const oc::PathControl& path, const MotionModel& model) {
  std::vector<Control> out;
  auto& p = const_cast<oc::PathControl&>(path);  // OMPL 1.5 has no const accessors for controls
  for (std::size_t i = 0; i < p.getControlCount(); ++i) {
    const Control u = read_control(p.getControl(i), model.control_dim());
    const long steps = std::lround(p.getControlDuration(i) / model.dt());
    for (long k = 0; k < steps; ++k) out.push_back(u);
  }
  return out;
}

}  // namespace bowc
