#pragma once
// Benchmark plots (PNG): one panel per environment and model, one column of dots per
// planner (each run; failures as red crosses along the top), the median as a bar. Time is
// on a log axis, since planners differ by orders of magnitude.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

enum class PlotMetric { time, length };

// Throws std::runtime_error when the file cannot be written.
void write_results_plot(const std::vector<nlohmann::json>& records, PlotMetric metric, const std::filesystem::path& png);

}  // namespace bowc
