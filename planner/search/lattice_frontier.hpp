#pragma once
// Breadth-first growth over a lattice of BOW's own extreme candidates, for a car tree whose
// every window start has retired.
//
// A car cannot turn in place, and where it starts in a pocket barely wider than its turning
// circle the only ways out are chains of arcs at full steering lock (docs/MEASUREMENTS.md,
// "Intel with the bicycle"). Random candidates rarely draw the lock (a setpoint within 1% of
// the cube's face), BO has nothing feasible to learn from, and the windows that are chosen
// commit stubs into cells already at their cap, until every selectable node has retired and
// the tree grows only from its root. The lattice replaces that fallback: the setpoints at
// the corners, edge midpoints and centre of [0,1]^m (for a car: speed 0, half, full x right
// lock, straight, left lock) are rolled out from frontier nodes in breadth-first order, and
// a piece joins the tree when it reaches a coarse state bin (position, heading, each velocity
// component) that no lattice piece has reached before. Those bins are what keep the search
// small: a breadth-first search over the same setpoints with fine bins (8 cm, 5 degrees)
// needs 176k states to leave intel's start pocket, with bins of 0.6 robot radii, 15 degrees
// and about a third of each velocity range 5.6k (bench/bicycle_reach.cpp).
//
// Given a cost-to-go field, the frontier is best-first rather than breadth-first: a node's
// priority is its time from the root plus its field cost over the top speed (A*, as
// iDb-A*'s search over its motion primitives). The bins go to the first states that reach
// them, and breadth first those face every way: out of unicycle1_v1's kink pocket (1.5 m
// wide, left by a U-turn at full lock) it runs out after some 420 expansions, where
// best-first reaches the goal (docs/MEASUREMENTS.md, "A lattice that turns round").
//
// Deterministic (it draws no random numbers); its rollouts reuse one buffer.
#include <cstdint>
#include <queue>
#include <unordered_set>
#include <vector>

#include "core/problem.hpp"
#include "plan/direction.hpp"
#include "search/motion_tree.hpp"
#include "search/rollout.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {

class LatticeFrontier {
 public:
  // commit_steps: a piece's longest length (children also at 5 and 10 steps when shorter);
  // required_steps: collision-free steps a primitive needs, as for a BOW candidate.
  // field: the tree's cost-to-go (best-first order), or null (breadth first).
  LatticeFrontier(const Problem& problem, Direction direction, double radius, int commit_steps, int required_steps,
                  const CostToGo* field = nullptr);

  // Expands the next frontier node of `tree` (the root first, on the first call): every
  // lattice setpoint is rolled out, and each piece reaching a new bin is handed to
  // add(parent, rollout, length), which must add rollout.states[1..length] under parent and
  // return the index of the first added node, or -1 to stop (e.g. a solution was found).
  // Returns false when the frontier is exhausted.
  template <class Add>
  bool expand(const MotionTree& tree, RolloutCounters& counters, Add&& add);

  long expansions() const { return expansions_; }

 private:
  std::uint64_t key(const State& s) const;
  struct Entry {
    double priority;
    double time;  // from the root (s)
    long order;   // ties go to the first queued
    int node;
    bool operator<(const Entry& o) const { return priority != o.priority ? priority > o.priority : order > o.order; }
  };
  void push(const MotionTree& tree, int node, double time);

  const Problem& problem_;
  Direction direction_;
  double radius_;
  int required_steps_;
  std::vector<int> child_steps_;      // ascending piece lengths that may become frontier nodes
  std::vector<std::uint64_t> child_keys_;  // their bins, for the piece at hand
  std::vector<Control> setpoints_;    // the lattice in [0,1]^m
  double inv_position_bin_;
  std::vector<double> velocity_lo_, inv_velocity_bin_;
  const CostToGo* field_;
  double inv_speed_;  // the model's top speed, inverted: field metres into seconds
  std::priority_queue<Entry> frontier_;
  long queued_ = 0;
  std::unordered_set<std::uint64_t> seen_;
  long expansions_ = 0;
  Rollout rollout_;
};

template <class Add>
bool LatticeFrontier::expand(const MotionTree& tree, RolloutCounters& counters, Add&& add) {
  if (seen_.empty()) {  // the first call: the root is the frontier
    push(tree, 0, 0.0);
    seen_.insert(key(tree.node(0).state));
  }
  if (frontier_.empty()) return false;
  const Entry top = frontier_.top();
  frontier_.pop();
  const int from = top.node;
  ++expansions_;
  const State origin = tree.node(from).state;
  const Vec3 here = problem_.model->position(origin);
  const int longest = child_steps_.back();
  for (const Control& z : setpoints_) {
    // Its pieces first, then (only if one reaches a new bin) the lookahead it needs to be free:
    // most pieces out of a pocket reach no new bin, and the lookahead is a third or more of
    // the steps.
    roll_out(problem_, direction_, origin, z, longest, required_steps_, radius_, here, rollout_, counters);
    if (rollout_.collided || rollout_.steps < longest) continue;
    int last = 0;
    for (std::size_t j = 0; j < child_steps_.size(); ++j) {
      child_keys_[j] = key(rollout_.states[static_cast<std::size_t>(child_steps_[j])]);
      if (!seen_.count(child_keys_[j])) last = child_steps_[j];
    }
    if (last == 0) continue;
    extend_roll_out(problem_, direction_, z, required_steps_, required_steps_, radius_, here, rollout_, counters);
    if (rollout_.collided || rollout_.steps < required_steps_) continue;
    const int first = add(from, rollout_, last);
    if (first < 0) return true;
    for (std::size_t j = 0; j < child_steps_.size() && child_steps_[j] <= last; ++j)
      if (seen_.insert(child_keys_[j]).second)
        push(tree, first + child_steps_[j] - 1, top.time + child_steps_[j] * problem_.model->dt());
  }
  return true;
}

}  // namespace bowc
