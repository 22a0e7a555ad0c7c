#include "model/fastest_steering.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace bowc {

std::vector<const SteeringFunction*> FastestSteering::alternatives(const State& from, const State& to,
                                                                   double budget) const {
  std::vector<std::pair<double, const SteeringFunction*>> scored;
  for (const auto& o : options_) {
    if (o->least_score(from, to) >= budget) continue;
    if (const double s = o->score(from, to); s >= 0.0 && s < budget) scored.emplace_back(s, o.get());
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const SteeringFunction*> out;
  for (const auto& [s, o] : scored) out.push_back(o);
  return out;
}

double FastestSteering::least_score(const State& from, const State& to) const {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& o : options_) least = std::min(least, o->least_score(from, to));
  return least;
}

double FastestSteering::score(const State& from, const State& to) const {
  double best = -1.0;
  for (const auto& o : options_)
    if (const double s = o->score(from, to); s >= 0.0 && (best < 0.0 || s < best)) best = s;
  return best;
}

std::optional<Bridge> FastestSteering::steer(const State& from, const State& to, BridgeCounters& counters) const {
  for (const SteeringFunction* o : alternatives(from, to, std::numeric_limits<double>::infinity()))
    if (auto b = o->steer(from, to, counters)) return b;
  return std::nullopt;
}

std::vector<State> FastestSteering::preview(const State& from, const State& to) const {
  const auto options = alternatives(from, to, std::numeric_limits<double>::infinity());
  return options.empty() ? std::vector<State>{} : options.front()->preview(from, to);
}

}  // namespace bowc
