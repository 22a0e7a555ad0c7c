#pragma once
// Every planner of the project, by name: BOWConnect and BOW (search/) and the OMPL baselines
// (baselines/), described without building them; and plan(), the one boundary every
// planner's answer passes. search/ and baselines/ know nothing of each other; this layer
// lists both.
#include <string>
#include <vector>

#include "plan/planner.hpp"

namespace bowc {

const std::vector<PlannerInfo>& planner_catalog();
std::vector<std::string> planner_names();
// Throws InputError("planner", "unknown planner 'x': expected ...").
const PlannerInfo& planner_info(const std::string& name, const std::string& field = "planner");

// Refuses a parameter name that no planner has (a typo such as windw_s), naming the chosen
// planner's own. Names another planner has are left alone: a problem file may carry
// parameters for several planners.
void check_param_names(const PlannerInfo& planner, const ParamValues& params, const std::string& field = "params");

// Whether the planner has a parameter of this name; and the planners that do, in the
// catalog's order (whose it is).
bool takes(const PlannerInfo& planner, const std::string& param);
std::vector<std::string> planners_taking(const std::string& param);

// Runs a planner and enforces the project's invariant on its answer: a solved result is the
// replay of its controls from the start and passes check_feasibility, or it is turned into
// a failure. Adds the planning time and the planner's name.
PlanResult plan(const PlannerInfo& info, Planner& planner, const PlanRequest& request);

}  // namespace bowc
