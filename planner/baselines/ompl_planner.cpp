#include "baselines/ompl_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <type_traits>

#include <ompl/base/PlannerData.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>

#include "baselines/ompl_space.hpp"
#include "plan/solution.hpp"

namespace bowc {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

// OMPL planners draw from their own RNG, seeded from a process-wide generator; reseeding
// it here makes a baseline run reproducible from the request's seed (for the planners
// that stop at their first solution; SST's answer also depends on when time runs out).
template <class P>
class Seeded final : public P {
 public:
  Seeded(const oc::SpaceInformationPtr& si, std::uint32_t seed) : P(si) { this->rng_.setLocalSeed(seed); }
  ~Seeded() override { free_witnesses(); }
  void clear() override {
    free_witnesses();
    P::clear();
  }
  // SST keeps its best solution to itself until its time is up (prevSolution_ is not empty
  // before the first one; its cost is infinite until then).
  bool has_solution() const {
    if constexpr (std::is_same_v<P, oc::SST>) return std::isfinite(this->prevSolutionCost_.value());
    else return this->getProblemDefinition()->hasExactSolution();
  }

 private:
  // OMPL 1.5's SST deletes its witnesses without freeing the state and control that each one
  // allocated (160-700 KB a run; LeakSanitizer): they are freed here first, and SST's own
  // clean-up then deletes what is left of them.
  void free_witnesses() {
    if constexpr (std::is_same_v<P, oc::SST>) {
      if (!this->witnesses_) return;
      std::vector<typename P::Motion*> witnesses;
      this->witnesses_->list(witnesses);
      for (auto* w : witnesses) {
        if (w->state_) this->si_->freeState(w->state_);
        if (w->control_) this->siC_->freeControl(w->control_);
        w->state_ = nullptr;
        w->control_ = nullptr;
      }
    }
  }
};

struct Made {
  ob::PlannerPtr planner;
  std::function<bool()> has_solution;
};

template <class P>
Made wrap(std::shared_ptr<Seeded<P>> p) {
  Seeded<P>* raw = p.get();
  return {p, [raw] { return raw->has_solution(); }};
}

// Each baseline: its name, what it is, and how it is built with our settings.
struct OmplKind {
  std::string name, description;
  std::function<Made(const oc::SpaceInformationPtr&, const OmplParams&, std::uint32_t)> make;
};

template <class P>
Made with_goal_bias(const oc::SpaceInformationPtr& si, const OmplParams& prm, std::uint32_t seed) {
  auto p = std::make_shared<Seeded<P>>(si, seed);
  p->setGoalBias(prm.goal_bias);
  return wrap(p);
}

const std::vector<OmplKind>& kinds() {
  static const std::vector<OmplKind> k = {
      {"rrt", "OMPL 1.5 control::RRT (baseline)", with_goal_bias<oc::RRT>},
      {"sst", "OMPL 1.5 control::SST, runs to its time limit (baseline)",
       [](const oc::SpaceInformationPtr& si, const OmplParams& prm, std::uint32_t seed) {
         auto p = std::make_shared<Seeded<oc::SST>>(si, seed);
         p->setGoalBias(prm.goal_bias);
         p->setSelectionRadius(prm.sst_selection_radius);
         p->setPruningRadius(prm.sst_pruning_radius);
         return wrap(p);
       }},
      {"est", "OMPL 1.5 control::EST (baseline)", with_goal_bias<oc::EST>},
      {"kpiece", "OMPL 1.5 control::KPIECE1 on the position projection (baseline)", with_goal_bias<oc::KPIECE1>},
      {"pdst", "OMPL 1.5 control::PDST on the position projection (baseline)", with_goal_bias<oc::PDST>},
  };
  return k;
}

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

}  // namespace

std::vector<PlannerInfo> ompl_planner_infos() {
  std::vector<PlannerInfo> out;
  for (std::size_t k = 0; k < kinds().size(); ++k) {
    PlannerInfo i;
    i.name = kinds()[k].name;
    i.description = kinds()[k].description;
    i.baseline = true;
    i.params = ompl_param_table().specs();
    i.make = [k](const ParamValues& values, const std::string& field) -> std::unique_ptr<Planner> {
      return std::make_unique<OmplPlanner>(k, parse_ompl_params(values, field));
    };
    out.push_back(std::move(i));
  }
  return out;
}

OmplPlanner::OmplPlanner(std::size_t kind, const OmplParams& params) : kind_(kind), params_(params) {}

PlanResult OmplPlanner::solve(const PlanRequest& req) {
  quiet_ompl();
  const Problem& problem = *req.problem;
  const OmplParams& prm = params_;
  OmplProblem op = make_ompl_problem(problem, prm, req.seed);
  Made made = kinds()[kind_].make(op.si, prm, static_cast<std::uint32_t>(req.seed * 2654435761u + 17u));
  made.planner->setProblemDefinition(op.pdef);
  made.planner->setup();

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double first = -1.0;
  const ob::PlannerTerminationCondition ptc([&] {
    if (first < 0 && made.has_solution()) first = elapsed();
    return elapsed() >= req.time_limit_s || (req.cancel && req.cancel->load(std::memory_order_relaxed));
  });
  const ob::PlannerStatus status = made.planner->solve(ptc);
  const double total = elapsed();

  PlanResult r;
  // OMPL's own benchmarking times solve() alone; so do we. Tearing down a large tree (up to
  // a second for EST's) is left out, as is PlannerData, which costs more than the search.
  r.solve_time_s = total;
  r.stats = {{"planner", kinds()[kind_].name},
             {"ompl_settings", to_json(prm)},
             {"propagation_steps", op.counters->propagation_steps.load()},
             {"collision_checks", op.counters->validity_checks.load()},
             {"ompl_status", status.asString()},
             {"time_per_phase_s", {{"solve", total}}}};
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    r.message = req.cancel && req.cancel->load() ? "cancelled"
                : status == ob::PlannerStatus::APPROXIMATE_SOLUTION
                    ? "no exact solution within the time limit (OMPL found only an approximate one)"
                    : "no solution within the time limit (" + status.asString() + ")";
    return r;
  }
  const auto* path = op.pdef->getSolutionPath()->as<oc::PathControl>();
  std::string why;
  auto traj = assemble_solution(problem, per_step_controls(*path, *problem.model), &why);
  if (!traj) {
    r.message = "OMPL's path failed our replay: " + why;
    return r;
  }
  r.solved = true;
  r.trajectory = std::move(*traj);
  r.first_solution_time_s = first >= 0 ? first : total;
  return r;
}

}  // namespace bowc
