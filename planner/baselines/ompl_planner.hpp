#pragma once
// OMPL 1.5's control planners as baselines behind our Planner interface: rrt, sst, est,
// kpiece (KPIECE1) and pdst. Their answer goes through the same replay and checks as ours.
#include <string>
#include <vector>

#include "search/planner.hpp"

namespace bowc {

class OmplPlanner final : public Planner {
 public:
  explicit OmplPlanner(std::string kind);  // one of ompl_planner_names()
  std::string name() const override { return kind_; }
  std::string description() const override;
  const std::vector<ParamSpec>& param_specs() const override;
  void check_params(const nlohmann::json& params) const override;
  PlanResult solve(const PlanRequest& request) override;

 private:
  std::string kind_;
};

const std::vector<std::string>& ompl_planner_names();
bool is_ompl_planner(const std::string& name);

}  // namespace bowc
