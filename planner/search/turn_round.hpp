#pragma once
// Out of a pocket in one steered bridge, for a model that cannot turn in place.
//
// A car whose start faces into a pocket little wider than its turning circle leaves it only
// by the right swing: out of unicycle1_v1's kink pocket, a little left first, then a U-turn
// at full lock to the right. Windows rarely draw it, and the lattice finds it only once it
// has filled the pocket (some 420 expansions). The model's steering drives such a swing
// exactly when it is asked for the right pose, and the cost-to-go field says which poses are
// worth asking for: points around the tree's node, each facing the field's way ahead there,
// tried in order of the time they promise (steered there, then the field's path at top
// speed); the first whose bridge is free is the way out (docs/MEASUREMENTS.md, "Turning round
// by steering").
#include <optional>

#include "core/problem.hpp"
#include "model/steering.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {

struct TurnRoundLimits {
  double reach = 2.0;    // poses within this of the node (m), on a square grid...
  double spacing = 0.1;  // ...this fine (m)
  int max_tries = 32;    // poses steered to (their previews checked), best first
};

struct TurnRound {
  Bridge bridge;  // from the node to the pose
  int tried = 0;  // poses steered to, this one included
};

// The first free bridge from `from` to a pose facing along `field`'s descent (its point
// `ahead` m on), the poses free for the robot and tried best promise first; nullopt when none
// of the best max_tries is.
std::optional<TurnRound> turn_round(const Problem& p, const SteeringFunction& steering, const CostToGo& field,
                                    const State& from, double radius, double ahead, BridgeCounters& counters,
                                    const TurnRoundLimits& limits = {});

}  // namespace bowc
