#pragma once
// OMPL 1.5's control planners as baselines behind our Planner interface: rrt, sst, est,
// kpiece (KPIECE1) and pdst. Their answer goes through the same replay and checks as ours.
#include <string>
#include <vector>

#include "baselines/ompl_params.hpp"
#include "plan/planner.hpp"

namespace bowc {

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(std::size_t kind, const OmplParams& params);  // kind: an index of ompl_planner_infos()
  PlanResult solve(const PlanRequest& request) override;

 private:
  std::size_t kind_;
  OmplParams params_;
};

// rrt, sst, est, kpiece, pdst as the catalog lists them.
std::vector<PlannerInfo> ompl_planner_infos();

}  // namespace bowc
