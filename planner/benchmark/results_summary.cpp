#include "benchmark/results_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "planners/planner_catalog.hpp"

namespace bowc {

namespace {

// A record may name a planner this build does not have (records gathered from elsewhere).
bool is_baseline(const std::string& planner) {
  for (const auto& i : planner_catalog())
    if (i.name == planner) return i.baseline;
  return false;
}

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(ss / (v.size() - 1));
  }
  return m;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double num(const nlohmann::json& r, const char* k) {
  return r.contains(k) && r[k].is_number() ? r[k].get<double>() : 0.0;
}

std::string fmt(double x, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

std::string cell(const MeanStd& m, int digits, bool bold) {
  if (m.n == 0) return "—";
  std::string s = fmt(m.mean, digits) + " ± " + fmt(m.std, digits);
  return bold ? "**" + s + "**" : s;
}

}  // namespace

std::vector<EnvironmentSummary> summarise(const std::vector<nlohmann::json>& records) {
  std::vector<EnvironmentSummary> out;
  std::map<std::pair<std::string, std::string>, std::size_t> env_at;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const nlohmann::json*>> runs;
  std::vector<std::string> planner_order;
  for (const auto& r : records) {
    const std::string env = r.value("environment", ""), model = r.value("model", ""), planner = r.value("planner", "");
    if (!env_at.count({env, model})) {
      env_at[{env, model}] = out.size();
      out.push_back({env, model, {}});
    }
    if (std::find(planner_order.begin(), planner_order.end(), planner) == planner_order.end())
      planner_order.push_back(planner);
    runs[{env, model, planner}].push_back(&r);
  }
  for (auto& e : out)
    for (const auto& planner : planner_order) {
      auto it = runs.find({e.environment, e.model, planner});
      if (it == runs.end()) continue;
      PlannerSummary s;
      s.planner = planner;
      std::vector<double> t, len, v, jerk, first, censored;
      for (const auto* r : it->second) {
        ++s.runs;
        if (r->contains("error")) ++s.crashed;
        const bool solved = r->value("solved", false);
        censored.push_back(solved ? num(*r, "time_s") : num(*r, "time_limit_s"));
        if (!solved) continue;
        ++s.solved;
        if (r->value("verified_feasible", false)) ++s.verified;
        t.push_back(num(*r, "time_s"));
        first.push_back(num(*r, "first_solution_time_s"));
        len.push_back(num(*r, "length_m"));
        v.push_back(num(*r, "avg_speed"));
        jerk.push_back(num(*r, "avg_jerk"));
      }
      s.time = mean_std(t);
      s.length = mean_std(len);
      s.speed = mean_std(v);
      s.jerk = mean_std(jerk);
      s.median_time = median(t);
      s.median_first_solution = median(first);
      s.censored_median_time = median(censored);
      e.planners.push_back(s);
    }
  return out;
}

std::string markdown_table(const std::vector<EnvironmentSummary>& all) {
  std::string md =
      "| Environment | Planner | Total Time (s) | Traj. Length | Succ. (%) | Avg. Velocity | Avg. Jerk | "
      "Median Time (s) | Median First Sol. (s) | Feasible |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& e : all) {
    // Best per column among planners that solved something: lowest time, length and jerk,
    // highest success and speed.
    double best_t = INFINITY, best_l = INFINITY, best_j = INFINITY, best_v = -INFINITY, best_s = -1, best_m = INFINITY;
    for (const auto& p : e.planners) {
      best_s = std::max(best_s, p.success_percent());
      if (!p.solved) continue;
      best_t = std::min(best_t, p.time.mean);
      best_l = std::min(best_l, p.length.mean);
      best_j = std::min(best_j, p.jerk.mean);
      best_v = std::max(best_v, p.speed.mean);
      best_m = std::min(best_m, p.median_time);
    }
    bool first = true;
    for (const auto& p : e.planners) {
      const std::string succ = fmt(p.success_percent(), 1);
      md += "| " + (first ? e.environment + " (" + e.model + ")" : std::string()) + " | " + p.planner + " | " +
            cell(p.time, 3, p.solved && p.time.mean == best_t) + " | " +
            cell(p.length, 3, p.solved && p.length.mean == best_l) + " | " +
            (p.success_percent() == best_s ? "**" + succ + "**" : succ) + " | " +
            cell(p.speed, 3, p.solved && p.speed.mean == best_v) + " | " +
            cell(p.jerk, 4, p.solved && p.jerk.mean == best_j) + " | " +
            (p.solved ? (p.median_time == best_m ? "**" + fmt(p.median_time, 3) + "**" : fmt(p.median_time, 3)) : "—") +
            " | " + (p.solved ? fmt(p.median_first_solution, 3) : "—") + " | " + std::to_string(p.verified) + "/" +
            std::to_string(p.solved) + (p.crashed ? " (" + std::to_string(p.crashed) + " crashed)" : "") + " |\n";
      first = false;
    }
  }
  return md;
}

std::string markdown_speedup(const std::vector<EnvironmentSummary>& all, const std::string& ours) {
  std::string md =
      "| Environment | " + ours + " median (s) | " + ours +
      " success | best OMPL baseline | its median (s) | its success | ratio |\n|---|---:|---:|---|---:|---:|---:|\n";
  for (const auto& e : all) {
    const PlannerSummary* us = nullptr;
    const PlannerSummary* best = nullptr;
    for (const auto& p : e.planners) {
      if (p.planner == ours) us = &p;
      if (is_baseline(p.planner) && (!best || p.censored_median_time < best->censored_median_time)) best = &p;
    }
    if (!us || !best) continue;
    const double ratio = us->censored_median_time > 0 ? best->censored_median_time / us->censored_median_time : 0.0;
    md += "| " + e.environment + " (" + e.model + ") | " + fmt(us->censored_median_time, 3) + " | " +
          std::to_string(us->solved) + "/" + std::to_string(us->runs) + " | " + best->planner + " | " +
          fmt(best->censored_median_time, 3) + " | " + std::to_string(best->solved) + "/" + std::to_string(best->runs) +
          " | " +
          // No ratio without a solution of ours; against a baseline that never solved, the
          // ratio is only a lower bound (its failures are counted at its time limit).
          (us->solved == 0 ? std::string("—") : (best->solved == 0 ? "> " : "") + fmt(ratio, 1) + "x") + " |\n";
  }
  return md;
}

nlohmann::json to_json(const std::vector<EnvironmentSummary>& all) {
  auto ms = [](const MeanStd& m) { return nlohmann::json{{"n", m.n}, {"mean", m.mean}, {"std", m.std}}; };
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : all) {
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& p : e.planners)
      ps.push_back({{"planner", p.planner}, {"runs", p.runs}, {"solved", p.solved}, {"verified_feasible", p.verified},
                    {"crashed", p.crashed}, {"success_percent", p.success_percent()}, {"time_s", ms(p.time)},
                    {"length_m", ms(p.length)}, {"avg_speed", ms(p.speed)}, {"avg_jerk", ms(p.jerk)},
                    {"median_time_s", p.median_time}, {"median_first_solution_time_s", p.median_first_solution},
                    {"censored_median_time_s", p.censored_median_time}});
    a.push_back({{"environment", e.environment}, {"model", e.model}, {"planners", ps}});
  }
  return a;
}

}  // namespace bowc
