#pragma once
// Every tunable of BOW and BOWConnect, with its default, range and meaning, in one table
// (plan/param_table.hpp) that also drives validation, `GET /api/planners` and the docs.
// Defaults were chosen by measurement (docs/MEASUREMENTS.md).
#include <string>
#include <vector>

#include "plan/param_table.hpp"

namespace bowc {

struct BowParams {
  double window_s = 3.0;          // BOW horizon T: each candidate control is held this long
  // The first part of the best rollout that joins the tree; 0: a third of the window (1 s
  // of the default 3 s, the reference implementation's 0.5-1 s).
  double commit_s = 0.0;
  double commit() const { return commit_s > 0.0 ? commit_s : window_s / 3.0; }
  double lookahead_s = 1.0;       // free motion required beyond the committed part
  int initial_samples = 5;        // random controls per window before the GP steers
  // Acquisition-chosen controls per window: two, not the reference implementation's three
  // (a cheaper window that still learns; docs/MEASUREMENTS.md, "The sample budget, tuned").
  int bo_samples = 2;
  int acquisition_candidates = 48;   // random points the acquisition is maximised over
  int acquisition_refine = 12;    // local perturbations of the best of them
  double length_scale = 0.35;     // SE kernel length-scale in the unit control cube
  double clearance_cap = 0.5;     // the constraint GP learns min(margin, cap) / cap
  double safety_margin = 0.002;   // added to the robot radius while growing trees (m)
  double goal_bias = 0.15;        // probability of steering at the goal (start, backwards)
  double connect_bias = 0.25;     // probability of steering at another tree's node
  int workers = 0;                // 0: the hardware threads, at least 2
  double backward_share = 0.5;    // fraction of the workers that grow backward (floor; >= 1 forward)
  bool deterministic = false;     // interleave the workers on one thread: same seed, same result
  bool adaptive_split = true;     // a backward worker turns forward once bridges prove not to close
  bool split_from_frontier = true;  // ... rooted at the forward tree's best node, not at the start
  bool backward_connects = true;  // backward workers do all the connecting; forward trees grow as BOW's
  bool goal_steering = true;      // forward trees steer new nodes near a goal state straight to it
  bool goal_shortcut = true;      // a solution is shortened by steered jumps before it is returned
  // One worker facing a goal state also grows a backward tree from it, in turn (bowconnect.cpp).
  bool lone_worker_backward_tree = true;
  // The other workers start once worker 0 has run this many windows: one tree solves most of
  // our problems in fewer, sooner than a second could start and help (docs/MEASUREMENTS.md,
  // "Where BOWConnect's milliseconds went").
  int stagger_windows = 40;
  // And, for a goal region, until worker 0 has also gone this many windows without getting
  // nearer the goal on the field (0: not): a tree that keeps progressing rarely gains from a
  // second one, which would only slow it (docs/MEASUREMENTS.md, "The second worker made and
  // joined only when it can help").
  int stagger_stall = 10;
  // But a goal state that worker 0's steered jumps have missed this often calls the others
  // at once (0: never): only the tree rooted there gets into a tight goal.
  int stagger_goal_misses = 4;
  // With two or more workers, a goal state the steering can bridge to starts every tree at once.
  bool goal_state_trees_at_once = true;
  // And where the steering joins only states at rest, every worker grows forward (racing).
  bool race_when_unbridgeable = true;
  double connect_radius = 0.0;    // 0: max(1 m, three robot radii)
  // Guidance by a cost-to-go field (world/cost_to_go.hpp, search/guided_frontier.hpp).
  bool guidance = true;
  double guided_share = 0.7;      // the share of windows that start best-first on the field
  // And a guided window that moved the tree's front this share of its committed reach nearer
  // the goal region is followed by another, whatever guided_share says (docs/MEASUREMENTS.md,
  // "Following the field while it leads").
  double guided_streak = 0.1;
  double guide_ahead_m = 0.0;     // how far along the field a guided window steers; 0: half a window's reach
  bool guided_reward = true;      // guided windows' reward is progress on the field, not toward a point
  // A guided window first rolls out the model's aimed candidate (MotionModel::aim_unit), and
  // commits it without the GPs' samples when it is free and gains at least this share of the
  // window's reach (top speed x window_s) on the field.
  bool aim_first = true;
  double aim_accept = 0.5;
  // ... and only from where the clearance beyond its radius is this many turning radii at top
  // speed, for a robot that moves along its heading: in a narrow passage an arc aimed along
  // the field at top speed ends where it cannot turn (docs/MEASUREMENTS.md, "Aimed windows").
  double aim_room = 0.25;
  // For models that cannot turn in place (the bicycle; ModelCapabilities::turns_in_place):
  double car_heading_weight = 1.0;  // nearest node by distance + weight * R_min * bearing error
  int car_cell_cap = 8;             // window starts per robot-radius cell (0: all nodes)
  int car_cell_cap_per_heading = 1;  // and this many more per 45-degree heading facet
  bool car_retire_no_progress = true;  // a window that gets no nearer its target counts against its node
  // A forward car tree whose start faces away from the way ahead steers round first
  // (turn_round.hpp).
  bool car_turn_round = true;
  bool car_lattice = true;          // a stalled forward tree grows by a lattice (lattice_frontier.hpp)
  // ... also once this many windows have not brought it 0.25 m nearer on the field (0: only
  // when every window start has retired), until one does.
  int car_lattice_stall = 200;
  // ... or this many while the tree has never got 0.25 m past its first window's nodes (its
  // start faces into a pocket; 0: car_lattice_stall alone).
  int car_lattice_root_stall = 50;
};

const ParamTable<BowParams>& bow_param_table();

// The table's parse plus the checks that relate two parameters; an InputError names
// <field>.<key>.
BowParams parse_bow_params(const ParamValues& params, const std::string& field = "params");

}  // namespace bowc
