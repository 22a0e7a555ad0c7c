#include "benchmark/results_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "render/glyphs.hpp"
#include "render/image.hpp"

namespace bowc {

namespace {

constexpr int kPanelW = 360, kPanelH = 240, kColumns = 3;
constexpr int kLeft = 52, kRight = 10, kTop = 24, kBottom = 30;  // plot area margins in a panel
const Rgb kInk{40, 40, 40}, kGrid{225, 225, 225}, kFail{200, 30, 30};

Rgb planner_colour(std::size_t i) {
  static const Rgb c[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {148, 103, 189},
                          {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}};
  return c[i % (sizeof c / sizeof c[0])];
}

std::string short_name(const std::string& p) {
  if (p == "bowconnect") return "BOWC";
  return p.substr(0, 6);
}

std::string tick_label(double v) {
  char b[32];
  if (v >= 1) std::snprintf(b, sizeof b, "%g", v);
  else std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

struct Series {
  std::vector<double> values;  // solved runs
  int failures = 0;
};

}  // namespace

void write_results_plot(const std::vector<nlohmann::json>& records, PlotMetric metric, const std::filesystem::path& png) {
  const char* key = metric == PlotMetric::time ? "time_s" : "length_m";
  std::vector<std::pair<std::string, std::string>> envs;
  std::vector<std::string> planners;
  std::map<std::tuple<std::string, std::string, std::string>, Series> data;
  std::map<std::pair<std::string, std::string>, double> limit;
  for (const auto& r : records) {
    const std::pair<std::string, std::string> e{r.value("environment", ""), r.value("model", "")};
    if (std::find(envs.begin(), envs.end(), e) == envs.end()) envs.push_back(e);
    const std::string p = r.value("planner", "");
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
    Series& s = data[{e.first, e.second, p}];
    limit[e] = std::max(limit[e], r.value("time_limit_s", 0.0));
    if (r.value("solved", false) && r[key].is_number()) s.values.push_back(r[key].get<double>());
    else ++s.failures;
  }
  const int rows = std::max<int>(1, (static_cast<int>(envs.size()) + kColumns - 1) / kColumns);
  const int cols = std::min<int>(kColumns, std::max<int>(1, static_cast<int>(envs.size())));
  Image img(cols * kPanelW, rows * kPanelH + 20);
  draw_text(img, 8, 6, metric == PlotMetric::time ? "PLANNING TIME (S, LOG SCALE); CROSSES: FAILED RUNS"
                                                  : "TRAJECTORY LENGTH (M); CROSSES: FAILED RUNS",
            kInk);

  for (std::size_t ei = 0; ei < envs.size(); ++ei) {
    const int ox = static_cast<int>(ei % kColumns) * kPanelW, oy = 20 + static_cast<int>(ei / kColumns) * kPanelH;
    const int x0 = ox + kLeft, x1 = ox + kPanelW - kRight, y0 = oy + kTop, y1 = oy + kPanelH - kBottom;
    const auto& e = envs[ei];
    draw_text(img, ox + kLeft, oy + 6, e.first + " (" + e.second + ")", kInk);

    // The value range over every planner of this panel.
    double lo = INFINITY, hi = 0.0;
    for (const auto& p : planners)
      for (double v : data[{e.first, e.second, p}].values) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    if (metric == PlotMetric::time) hi = std::max(hi, limit[e]);
    if (!(hi > 0)) hi = 1.0;
    const bool logy = metric == PlotMetric::time;
    if (logy) {
      lo = std::pow(10.0, std::floor(std::log10(std::min(lo, hi) > 0 ? std::min(lo, hi) : hi / 10)));
      hi = std::pow(10.0, std::ceil(std::log10(hi)));
      if (lo >= hi) lo = hi / 10;
    } else {
      lo = 0.0;
      hi *= 1.1;
    }
    auto y_of = [&](double v) {
      const double t = logy ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
      return y1 - t * (y1 - y0 - 12);  // the top 12 px are the failure band
    };

    // Axes and ticks.
    std::vector<double> ticks;
    if (logy)
      for (double t = lo; t <= hi * 1.0001; t *= 10) ticks.push_back(t);
    else
      for (int k = 0; k <= 4; ++k) ticks.push_back(lo + (hi - lo) * k / 4.0);
    for (double t : ticks) {
      const double y = y_of(t);
      img.line(x0, y, x1, y, kGrid);
      const std::string s = tick_label(t);
      draw_text(img, x0 - 4 - text_width(s), static_cast<int>(y) - 3, s, kInk);
    }
    img.line(x0, y0, x0, y1, kInk);
    img.line(x0, y1, x1, y1, kInk);

    const double slot = static_cast<double>(x1 - x0) / std::max<std::size_t>(1, planners.size());
    for (std::size_t pi = 0; pi < planners.size(); ++pi) {
      const Series& s = data[{e.first, e.second, planners[pi]}];
      const double cx = x0 + slot * (pi + 0.5);
      const std::string label = short_name(planners[pi]);
      draw_text(img, static_cast<int>(cx) - text_width(label) / 2, y1 + 6, label, kInk);
      const Rgb c = planner_colour(pi);
      for (std::size_t k = 0; k < s.values.size(); ++k) {
        const double jitter = (static_cast<double>(k % 7) - 3.0) * 2.0;
        img.disc(cx + jitter, y_of(std::max(s.values[k], lo)), 2.5, c, 0.8);
      }
      for (int k = 0; k < s.failures; ++k) {
        const double fx = cx + (k % 7 - 3) * 3.0, fy = y0 + 4;
        img.line(fx - 2, fy - 2, fx + 2, fy + 2, kFail);
        img.line(fx - 2, fy + 2, fx + 2, fy - 2, kFail);
      }
      if (!s.values.empty()) {
        std::vector<double> v = s.values;
        std::sort(v.begin(), v.end());
        const double med = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
        const double y = y_of(std::max(med, lo));
        img.line(cx - slot * 0.35, y, cx + slot * 0.35, y, kInk, 2.0);
      }
    }
  }
  img.write_png(png);
}

}  // namespace bowc
