#include "baselines/planner_arena_log.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

namespace bowc {

namespace ob = ompl::base;

namespace {

// Per-run properties, with OMPL's type suffixes; the order is the file's column order.
const std::vector<std::string>& property_names() {
  static const std::vector<std::string> names = {
      "average jerk REAL", "average speed REAL", "first solution time REAL", "min clearance REAL",
      "seed INTEGER",      "solution length REAL", "solved BOOLEAN",        "status ENUM",
      "time REAL",         "verified feasible BOOLEAN"};
  return names;
}

std::string value_or_empty(const nlohmann::json& r, const char* k) {
  if (!r.contains(k) || !r[k].is_number()) return "";
  std::ostringstream s;
  s.precision(10);
  s << r[k].get<double>();
  return s.str();
}

}  // namespace

std::vector<ArenaLog> planner_arena_logs(const std::vector<nlohmann::json>& records, const std::string& host,
                                         const std::string& started) {
  std::vector<std::pair<std::string, std::string>> envs;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> planners;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const nlohmann::json*>> runs;
  for (const auto& r : records) {
    const std::pair<std::string, std::string> key{r.value("environment", ""), r.value("model", "")};
    if (std::find(envs.begin(), envs.end(), key) == envs.end()) envs.push_back(key);
    auto& ps = planners[key];
    const std::string p = r.value("planner", "");
    if (std::find(ps.begin(), ps.end(), p) == ps.end()) ps.push_back(p);
    runs[{key.first, key.second, p}].push_back(&r);
  }
  std::vector<ArenaLog> out;
  for (const auto& key : envs) {
    double max_time = 0.0, total = 0.0;
    std::size_t per_planner = 0;
    for (const auto& p : planners[key]) {
      const auto& rs = runs[{key.first, key.second, p}];
      per_planner = std::max(per_planner, rs.size());
      for (const auto* r : rs) {
        max_time = std::max(max_time, r->value("time_limit_s", 0.0));
        if ((*r)["time_s"].is_number()) total += (*r)["time_s"].get<double>();
      }
    }
    std::ostringstream o;
    // Debian defines OMPL_VERSION as ""; the numeric parts are right.
    o << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << "\n";
    o << "Experiment " << key.first << " (" << key.second << ")\n";
    o << "0 experiment properties\n";
    o << "Running on " << host << "\n";
    o << "Starting at " << started << "\n";
    o << "<<<|\nBOWConnect Studio benchmark: environment " << key.first << ", model " << key.second
      << "; every planner on the same model, world and swept collision check\n|>>>\n";
    o << "0 is the random seed\n";
    o << max_time << " seconds per run\n";
    o << "0 MB per run\n";
    o << per_planner << " runs per planner\n";
    o << total << " seconds spent to collect the data\n";
    o << "1 enum type\nstatus";
    for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
      o << '|' << ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString();
    o << "\n" << planners[key].size() << " planners\n";
    for (const auto& p : planners[key]) {
      o << p << "\n0 common properties\n" << property_names().size() << " properties for each run\n";
      for (const auto& n : property_names()) o << n << "\n";
      const auto& rs = runs[{key.first, key.second, p}];
      o << rs.size() << " runs\n";
      for (const auto* r : rs) {
        const bool solved = r->value("solved", false);
        const int status = r->contains("error") ? ob::PlannerStatus::CRASH
                           : solved             ? ob::PlannerStatus::EXACT_SOLUTION
                                                : ob::PlannerStatus::TIMEOUT;
        o << value_or_empty(*r, "avg_jerk") << "; " << value_or_empty(*r, "avg_speed") << "; "
          << value_or_empty(*r, "first_solution_time_s") << "; " << value_or_empty(*r, "min_clearance_m") << "; "
          << r->value("seed", 0) << "; " << value_or_empty(*r, "length_m") << "; " << (solved ? 1 : 0) << "; "
          << status << "; " << value_or_empty(*r, "time_s") << "; " << (r->value("verified_feasible", false) ? 1 : 0)
          << "; \n";
      }
      o << ".\n";
    }
    out.push_back({key.first, key.second, o.str()});
  }
  return out;
}

}  // namespace bowc
