#pragma once
// Several exact steerings of one model used as one: for each pair, the fastest by its score
// that steers. A unicycle that turns in place has two kinds of bridge: turn, drive, turn (it
// always exists, but a turn in place is slow: 0.5 rad/s) and Dubins paths driven at speed,
// which turn while they move and, where there is room, take less time (Dynobench's parallel
// parking, 4.65 -> 4.00 s: docs/MEASUREMENTS.md).
#include <memory>
#include <vector>

#include "model/steering.hpp"

namespace bowc {

class FastestSteering final : public SteeringFunction {
 public:
  explicit FastestSteering(std::vector<std::unique_ptr<const SteeringFunction>> options)
      : options_(std::move(options)) {}

  // The least score of the options that would try the pair; negative when none would.
  double score(const State& from, const State& to) const override;
  // The first bridge of the options by ascending score.
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;
  // The fastest option's preview.
  std::vector<State> preview(const State& from, const State& to) const override;
  double least_score(const State& from, const State& to) const override;
  // The options that would try the pair within the budget, by ascending score; an option's
  // least score above the budget spares its score.
  std::vector<const SteeringFunction*> alternatives(const State& from, const State& to, double budget) const override;

 private:
  std::vector<std::unique_ptr<const SteeringFunction>> options_;
};

}  // namespace bowc
