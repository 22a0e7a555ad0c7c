#include "baselines/ompl_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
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
#include "search/solution.hpp"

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
  // SST keeps its best solution to itself until its time is up (prevSolution_ is not empty
  // before the first one; its cost is infinite until then).
  bool has_solution() const {
    if constexpr (std::is_same_v<P, oc::SST>) return std::isfinite(this->prevSolutionCost_.value());
    else return this->getProblemDefinition()->hasExactSolution();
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

Made make(const std::string& kind, const oc::SpaceInformationPtr& si, const OmplParams& prm, std::uint32_t seed) {
  if (kind == "rrt") {
    auto p = std::make_shared<Seeded<oc::RRT>>(si, seed);
    p->setGoalBias(prm.goal_bias);
    return wrap(p);
  }
  if (kind == "sst") {
    auto p = std::make_shared<Seeded<oc::SST>>(si, seed);
    p->setGoalBias(prm.goal_bias);
    p->setSelectionRadius(prm.sst_selection_radius);
    p->setPruningRadius(prm.sst_pruning_radius);
    return wrap(p);
  }
  if (kind == "est") {
    auto p = std::make_shared<Seeded<oc::EST>>(si, seed);
    p->setGoalBias(prm.goal_bias);
    return wrap(p);
  }
  if (kind == "kpiece") {
    auto p = std::make_shared<Seeded<oc::KPIECE1>>(si, seed);
    p->setGoalBias(prm.goal_bias);
    return wrap(p);
  }
  auto p = std::make_shared<Seeded<oc::PDST>>(si, seed);
  p->setGoalBias(prm.goal_bias);
  return wrap(p);
}

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

}  // namespace

const std::vector<std::string>& ompl_planner_names() {
  static const std::vector<std::string> names = {"rrt", "sst", "est", "kpiece", "pdst"};
  return names;
}

bool is_ompl_planner(const std::string& name) {
  const auto& n = ompl_planner_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

OmplPlanner::OmplPlanner(std::string kind) : kind_(std::move(kind)) {}

std::string OmplPlanner::description() const {
  if (kind_ == "rrt") return "OMPL 1.5 control::RRT (baseline)";
  if (kind_ == "sst") return "OMPL 1.5 control::SST, runs to its time limit (baseline)";
  if (kind_ == "est") return "OMPL 1.5 control::EST (baseline)";
  if (kind_ == "kpiece") return "OMPL 1.5 control::KPIECE1 on the position projection (baseline)";
  return "OMPL 1.5 control::PDST on the position projection (baseline)";
}

const std::vector<ParamSpec>& OmplPlanner::param_specs() const { return ompl_param_specs(); }

void OmplPlanner::check_params(const nlohmann::json& params) const { parse_ompl_params(params); }

PlanResult OmplPlanner::solve(const PlanRequest& req) {
  quiet_ompl();
  const Problem& problem = *req.problem;
  const OmplParams prm = parse_ompl_params(req.params);
  OmplProblem op = make_ompl_problem(problem, prm, req.seed);
  Made made = make(kind_, op.si, prm, static_cast<std::uint32_t>(req.seed * 2654435761u + 17u));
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
  r.stats = {{"planner", kind_},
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
