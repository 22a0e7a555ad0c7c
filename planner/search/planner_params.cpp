#include "search/planner_params.hpp"

#include "util/input_error.hpp"

namespace bowc {

// The parameters of the car-like search (a model that cannot turn in place).
const CapabilityCondition kCarsOnly = {{"turns_in_place", false}};
const CapabilityCondition kAlongHeading = {{"holonomic", false}};

const ParamTable<BowParams>& bow_param_table() {
  using P = BowParams;
  static const ParamTable<BowParams> table({
      {"window_s", &P::window_s, 0.3, 10.0, "BOW horizon: how long each candidate control is held (s)"},
      {"commit_s", &P::commit_s, 0.0, 5.0, "how much of the best rollout joins the tree per window (s); 0 = a third of window_s"},
      {"lookahead_s", &P::lookahead_s, 0.0, 10.0, "collision-free motion a candidate needs beyond the committed part (s)"},
      {"initial_samples", &P::initial_samples, 1, 32, "random controls per window before the GP steers"},
      {"bo_samples", &P::bo_samples, 0, 32, "acquisition-chosen controls per window"},
      {"acquisition_candidates", &P::acquisition_candidates, 8, 5000, "random points the acquisition is maximised over"},
      {"acquisition_refine", &P::acquisition_refine, 0, 1000, "local perturbations of the best acquisition point"},
      {"length_scale", &P::length_scale, 0.02, 5.0, "SE kernel length-scale in the unit control cube"},
      {"clearance_cap", &P::clearance_cap, 0.05, 5.0, "the constraint GP learns min(clearance margin, cap) (m)"},
      {"safety_margin", &P::safety_margin, 0.0, 0.5, "extra radius while growing trees (m)"},
      {"goal_bias", &P::goal_bias, 0.0, 1.0, "probability of steering at the goal (backward trees: the start)"},
      {"connect_bias", &P::connect_bias, 0.0, 1.0, "probability of steering at another tree's node"},
      {"workers", &P::workers, 0, 64, "worker trees, each on its own thread; 0 = the hardware threads (at least 2); 1 = one forward tree (with lone_worker_backward_tree and a goal state, a forward and a backward tree in turn on one thread)"},
      {"lone_worker_backward_tree", &P::lone_worker_backward_tree, 0, 1, "with one worker and a goal that is a whole state (Dynobench's): the worker also grows a backward tree rooted at the goal state, taking turns window by window with its forward tree on its one thread, as deterministic runs interleave every worker; not where the model's steering reaches only states at rest (nothing could bridge the trees), nor with a backward_share below 0.5, whose split of two trees has no backward one (off: one forward tree, which reaches the goal state only by steered jumps)"},
      {"backward_share", &P::backward_share, 0.0, 1.0, "fraction of the workers that grow backward trees from the goal (rounded down; at least one tree grows forward); 0 = every worker grows its own forward tree"},
      {"deterministic", &P::deterministic, 0, 1, "interleave the workers on one thread so that a seed fixes the result"},
      {"adaptive_split", &P::adaptive_split, 0, 1, "a backward worker starts over as a forward tree once bridges prove not to close (4 attempts and none joined, or 2000 pairs looked at and none worth a try): the planner finds out during the run whether the backward trees pay for their core"},
      {"split_from_frontier", &P::split_from_frontier, 0, 1, "with adaptive_split: the turned worker's forward tree starts at the first forward tree's node with the least path left on the cost-to-go field (its controls from the start kept as a prefix), racing it from there; false: from the start"},
      {"backward_connects", &P::backward_connects, 0, 1, "the backward workers do all the connecting: each looks up its own new states and the forward trees' new ones in the opposite trees, and only they aim windows at the other trees' nodes (connect_bias), so that a forward tree grows exactly as BOW's one tree does and spends no time on bridges (off: every worker looks up its own new states and aims at the others)"},
      {"goal_steering", &P::goal_steering, 0, 1, "a goal that is a whole state (Dynobench's problems), with a model that steers exactly: forward trees steer their new nodes near the goal straight to it, as a one-node backward tree would be bridged (off: only the backward trees reach it)"},
      {"goal_shortcut", &P::goal_shortcut, 0, 1, "a goal that is a whole state, with a model that steers exactly: before a solution is returned it is shortened by steered jumps, from every third state to the farthest later one (or the goal state) that the steering reaches sooner, in sight and free of obstacles"},
      {"stagger_windows", &P::stagger_windows, 0, 100000, "worker 0 (a forward tree) grows alone for this many windows before the other workers start (0: all at once): a problem one tree solves in a few milliseconds does not pay for starting, feeding and joining the others"},
      {"stagger_stall", &P::stagger_stall, 0, 100000, "with guidance, a goal region and stagger_windows above 0: after stagger_windows the other workers wait until worker 0 has also gone this many windows without getting 0.25 m nearer the goal on the field (0: they do not wait); a tree that keeps progressing is seldom helped by a second, which slows it by sharing the cores' cache and memory"},
      {"stagger_goal_misses", &P::stagger_goal_misses, 0, 100000, "a goal that is a whole state: once worker 0's steered jumps to it (goal_steering) have missed this many times, the other workers start without waiting out stagger_windows (0: they wait); only the tree rooted at the goal gets into a goal among obstacles"},
      {"goal_state_trees_at_once", &P::goal_state_trees_at_once, 0, 1, "a goal that is a whole state, with a steering that bridges moving states (not the second-order unicycle's or the planar quadrotor's): with two or more workers, all start at once, not after stagger_windows, since only the tree rooted at the goal (or a lucky jump) reaches it; a lone worker's second tree, which takes half its thread, still waits"},
      {"race_when_unbridgeable", &P::race_when_unbridgeable, 0, 1, "a goal that is a whole state, with a steering that joins only states at rest (the second-order unicycle's, the planar quadrotor's): every worker grows a forward tree from the start, racing, since nothing bridges a backward tree but its root, which the forward trees' jumps reach anyway (off: backward_share decides)"},
      {"connect_radius", &P::connect_radius, 0.0, 10.0, "how near two trees' states must be to try a bridge (m); 0 = max(1 m, three robot radii)"},
      {"guidance", &P::guidance, 0, 1, "grow trees best-first along a cost-to-go field over the map (shortest paths round the walls, for the robot's radius): windows start at the node with the least path left and steer along the field"},
      {"guided_share", &P::guided_share, 0.0, 1.0, "with guidance: the share of windows that are guided (the rest explore as without it)"},
      {"guided_streak", &P::guided_streak, 0.0, 1.0, "with guidance and a goal region: a guided window that brought the tree's front (its node nearest the goal on the field) this share of its committed reach (top speed x commit) nearer is followed by another guided window, whatever guided_share says, so that where the field's way is open the tree follows it without exploring; the share applies again after one that did not (0: off; a goal that is a whole state, Dynobench's, is reached through the tree rooted there, and keeps exploring)"},
      {"guide_ahead_m", &P::guide_ahead_m, 0.0, 20.0, "with guidance: how far along the field a guided window steers (m); 0 = half of the top speed times window_s"},
      {"guided_reward", &P::guided_reward, 0, 1, "with guidance: a guided window's reward is its progress on the field (the length of path left), not toward a point ahead on it"},
      {"aim_first", &P::aim_first, 0, 1, "with guidance: a guided window's first candidate is the model's control aimed straight at the field's way ahead (where the model offers one: the unicycle's arc through it, the quadrotor's straight line), and when that is free and gains aim_accept of the window's reach on the field it is committed at once, without the GPs' samples (in open space one rollout instead of a Bayesian optimisation)"},
      {"aim_accept", &P::aim_accept, 0.0, 1.0, "with aim_first: the share of the window's reach (top speed x window_s) the aimed candidate must gain on the field to be committed without the GPs"},
      {"aim_room", &P::aim_room, 0.0, 10.0, "with aim_first, a robot that moves along its heading: a window aims only from a node whose clearance beyond the robot's radius is this many turning radii at top speed (top speed / top turn rate); in a narrow passage an arc aimed along the field at top speed ends where the robot cannot turn", &kAlongHeading},
      {"car_heading_weight", &P::car_heading_weight, 0.0, 10.0, "models that cannot turn in place (the bicycle): windows start from the node minimising distance + weight * turning radius * bearing error to the target; 0 = nearest by distance", &kCarsOnly},
      {"car_cell_cap", &P::car_cell_cap, 0, 1000, "models that cannot turn in place: at most this many nodes per robot-radius cell are window starts (0 = all)", &kCarsOnly},
      {"car_cell_cap_per_heading", &P::car_cell_cap_per_heading, 0, 100, "models that cannot turn in place: beyond car_cell_cap, this many more window starts per cell for each 45-degree facet of the heading (0 = none)", &kCarsOnly},
      {"car_retire_no_progress", &P::car_retire_no_progress, 0, 1, "models that cannot turn in place: a window that commits motion but gets no nearer its target counts as a failure of its node", &kCarsOnly},
      {"car_lattice", &P::car_lattice, 0, 1, "models that cannot turn in place: once every window start of the forward tree has retired, it grows breadth first by the setpoints {0, 0.5, 1}^m (for the bicycle stop/half/full speed x right lock/straight/left lock) instead of from its root alone; with guidance best-first on the field, not breadth first", &kCarsOnly},
      {"car_turn_round", &P::car_turn_round, 0, 1, "models that cannot turn in place, with guidance and a steering function: a forward tree whose start faces more than 2 rad (115 degrees) from the field's way ahead first steers from its start to the best free pose within 2 m that faces along that way (a U-turn out of a pocket), before any window", &kCarsOnly},
      {"car_lattice_stall", &P::car_lattice_stall, 0, 100000, "models that cannot turn in place, with car_lattice and guidance: after this many windows that bring the forward tree no 0.25 m nearer the goal on the field, it grows by its lattice until a node does (0 = only once every window start has retired)", &kCarsOnly},
      {"car_lattice_root_stall", &P::car_lattice_root_stall, 0, 100000, "models that cannot turn in place, with car_lattice and guidance: as car_lattice_stall, but after this many windows while the forward tree has never got 0.25 m nearer the goal on the field than its first window's nodes (its start faces into a pocket), for phases of at most 250 expansions between such waits (0 = car_lattice_stall alone)", &kCarsOnly},
  });
  return table;
}

BowParams parse_bow_params(const ParamValues& params, const std::string& field) {
  BowParams p = bow_param_table().parse(params, field);
  if (p.commit() > p.window_s)
    throw InputError(field + ".commit_s", field + ".commit_s must not exceed " + field + ".window_s");
  if (p.initial_samples + p.bo_samples > 48)
    throw InputError(field + ".bo_samples", "initial_samples + bo_samples must be at most 48 (the GP's capacity)");
  return p;
}

}  // namespace bowc
