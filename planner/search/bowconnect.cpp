#include "search/bowconnect.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <future>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

#include "search/bow_window.hpp"
#include "search/bridge_solver.hpp"
#include "search/car_approach.hpp"
#include "search/guided_frontier.hpp"
#include "search/lattice_frontier.hpp"
#include "search/motion_tree.hpp"
#include "search/planner_params.hpp"
#include "search/turn_round.hpp"
#include "search/worker_threads.hpp"
#include "core/robot_checks.hpp"
#include "plan/solution.hpp"

namespace bowc {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// How this model's trees grow and join, chosen once at set-up from what the model declares
// (MotionModel::capabilities(), steering()), never from its name.
struct GrowthPolicy {
  GrowthPolicy(const MotionModel& m, const BowParams& bp)
      : steering(m.steering()), heading_aware(!m.capabilities().turns_in_place), holonomic(m.capabilities().holonomic),
        rest_roots(m.capabilities().rests_exactly), max_speed(m.capabilities().max_speed),
        approach_turn(heading_aware ? bp.car_heading_weight * m.capabilities().min_turning_radius_m : 0.0) {}
  // Exact bridges by the model's steering function; nullptr: the shooting solver.
  const SteeringFunction* steering;
  // A model that cannot turn in place chooses window starts by distance and heading, caps
  // them per cell (and per heading facet), retires nodes whose windows make no progress,
  // restarts a backward tree whose nodes all retired, and leaves pockets by a lattice.
  bool heading_aware;
  bool holonomic;        // moves in any direction: the bridge gate does not ask for the target ahead
  bool rest_roots;       // backward roots at rest (the model reaches rest exactly)
  double max_speed;
  double approach_turn;  // car_approach_cost's length per radian of bearing error
};

// A node of an opposite tree that passed the gate, with its score (lower: easier to bridge).
struct Candidate {
  double score;
  int node;
  Vec3 position;
};

struct PhaseTimes {
  double sample_s = 0, window_s = 0, connect_s = 0;
  double grow_s = 0;  // adding a window's states to the tree and the frontier
};

struct Worker {
  int id;
  // Atomic: a backward worker may turn forward mid-run (adaptive_split) while others read it.
  std::atomic<Direction> dir;
  MotionTree tree;
  std::optional<BowWindow> window;
  Rng rng;
  WindowStats stats;
  BridgeCounters bridges;
  long connection_attempts = 0;
  long gate_rejections = 0;
  long gate_calls = 0;
  long sight_rejections = 0;  // gated pairs with an obstacle between them: no bridge tried
  long failed_windows = 0;
  long rejected_solutions = 0;  // goal arrivals whose replay failed a check (should stay 0)
  long goal_jumps_missed = 0;   // steer_to_goal_state's tries that found no free jump
  long lattice_nodes = 0;       // nodes added by the lattice (lattice_frontier.hpp)
  long lattice_phases = 0;      // times a stalled forward car tree turned to its lattice
  long phase_expansions = 0;    // of the lattice phase under way (0: none is)
  long first_lattice_window = -1;  // the window count when its first lattice phase began
  bool turn_round_tried = false;   // turn_round.hpp, once a tree
  long turned_round_at_window = -1;  // the window count when it turned round by steering
  // A forward tree's progress on the field: the least cost-to-go of its nodes, recorded in
  // steps of kProgressStep, and the window count when it last took one (car_lattice_stall).
  double best_field = CostToGo::kUnreachable;
  long progress_window = 0;
  bool left_root = false;  // progressed at least once beyond its first window's nodes
  long iterations = 0;          // calls of iterate()
  // A forward tree rooted mid-way (turn_forward with split_from_frontier): the controls from
  // the start to its root. Written under the tree's lock (others read it for bridges).
  std::vector<Control> prefix;
  long turned_forward_at = -1;  // the window at which this backward worker turned forward (adaptive_split)
  // Bumped when the tree starts over (turn_forward), so that others' cursors into it restart.
  std::atomic<int> generation{0};
  // backward_connects: per forward worker (by id), how far this backward worker has looked
  // up that tree's nodes, and in which of its generations.
  struct Cursor {
    int generation = -1;
    int next = 0;
  };
  std::vector<Cursor> cursors;
  PhaseTimes times;
  std::vector<Candidate> candidates;  // try_connections' scratch, reused window after window
  EdgeEvent edges;                    // add_chain's scratch for the observer, likewise
  std::optional<GuidedFrontier> guide;  // best-first window starts by the cost-to-go (guidance)
  long guided_windows = 0;
  bool guided_progressed = false;  // the last guided window advanced the tree's front (guided_streak)
  double guided_front = CostToGo::kUnreachable;  // the least cost on the guide of any node so far
  // A forward car tree's growth once every window start has retired (iterate()).
  std::optional<LatticeFrontier> lattice;

  // The tree (with its root) is made at once, since others may read it; the window and the
  // lattice, most of a worker's memory, only when it starts growing (start_growing()).
  Worker(int i, Direction d, double cell, int dimension, double coarse, Rng r)
      : id(i), dir(d), tree(d, cell, dimension, coarse), rng(r) {}

  // Makes the window (and a forward car tree's lattice, best-first on `field`, the cost-to-go
  // to the goal, when there is one) for growing in direction d.
  void start_growing(const Problem& p, const BowParams& bp, const GrowthPolicy& policy, double radius, Direction d,
                     const CostToGo* field) {
    window.emplace(p, bp, d, radius);
    lattice.reset();
    if (bp.car_lattice && d == Direction::Forward && policy.heading_aware)
      lattice.emplace(p, d, radius, window->commit_steps(), window->required_steps(), field);
    best_field = CostToGo::kUnreachable;
    progress_window = stats.windows;
    left_root = false;
    turn_round_tried = false;
  }
};

// Everything the workers share.
struct Search {
  Search(const Problem& p, const BowParams& bp, const PlanRequest& r)
      : problem(p), params(bp), request(r), policy(*p.model, bp), radius(p.robot_radius + bp.safety_margin),
        t0(Clock::now()) {}
  const Problem& problem;
  const BowParams& params;
  const PlanRequest& request;
  const GrowthPolicy policy;
  double radius;          // robot radius plus the growth safety margin
  double connect_radius = 0.0;
  double cell = 0.15;     // the spatial hash's cell (see solve())
  std::vector<std::unique_ptr<Worker>> workers;
  // The cost-to-go to the goal region (forward trees) and to the start (backward trees).
  std::shared_ptr<const CostToGo> to_goal;
  std::shared_ptr<const CostToGo> to_start;  // built by the first backward worker to need it
  std::once_flag to_start_once;
  double guide_ahead = 0.0;  // how far ahead on the field a guided window steers (m)
  std::atomic<bool> stop{false};
  // Every worker's bridge attempts, and how many the bridge solver or steering function
  // joined (before collision checks): whether bridges close here at all.
  std::atomic<long> bridge_attempts{0}, bridges_joined{0};
  std::atomic<long> gate_calls{0}, gate_passes{0};  // likewise for the kinematic gate
  std::mutex solution_mutex;
  std::optional<Trajectory> solution;
  std::string solution_kind;
  Clock::time_point t0;
  double first_solution_time = 0.0;
  long shortcut_steps = 0;  // steps the goal shortcut took off the solution
  std::string last_reject;

  bool should_stop() const {
    return stop.load(std::memory_order_relaxed) ||
           (request.cancel && request.cancel->load(std::memory_order_relaxed)) ||
           seconds_since(t0) - (request.gate ? request.gate->paused_seconds() : 0.0) >= request.time_limit_s;
  }

  // Keeps the reason a candidate solution failed its checks, for the stats.
  void reject(const std::string& why) {
    std::lock_guard lock(solution_mutex);
    last_reject = why;
  }

  void offer(Trajectory t, const std::string& kind) {
    // Shortened before the lock: another worker's offer meanwhile simply wins.
    long saved = 0;
    if (params.goal_shortcut && !stop.load(std::memory_order_relaxed))
      if (auto shorter = shorten_by_steering(problem, t)) {
        saved = static_cast<long>(t.controls.size() - shorter->controls.size());
        t = std::move(*shorter);
      }
    std::lock_guard lock(solution_mutex);
    if (solution) return;
    shortcut_steps = saved;
    first_solution_time = seconds_since(t0);
    solution = std::move(t);
    solution_kind = kind;
    stop = true;
    if (request.observer) {
      std::vector<Vec3> pts;
      for (const auto& s : solution->states) pts.push_back(problem.model->position(s));
      request.observer->on_solution(pts);
    }
  }
};

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// A root for a backward tree: a collision-free state in the goal region with a random
// heading. Not at rest: under the unicycle's and quadrotor's first-order velocity lag an
// exact standstill is only approached asymptotically, so no motion ends at rest and a tree
// rooted there could never grow. The root instead moves at a cruise velocity reached by a
// short random manoeuvre (so it is within every limit), carried to the sampled position
// (the dynamics are translation invariant). The goal leaves speed free.
std::optional<State> sample_goal_state(const Problem& p, const GrowthPolicy& policy, Rng& rng, double radius) {
  // A goal that is a whole state (Dynobench's) is the root itself: what the backward tree
  // was made for, since its bridges then end exactly there.
  if (p.goal_state) return p.goal_state->state;
  const int d = p.world->dimension();
  for (int tries = 0; tries < 200; ++tries) {
    Vec3 q = p.goal;
    Vec3 off;
    do {
      off = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), d == 3 ? rng.uniform(-1, 1) : 0.0);
    } while (off.squaredNorm() > 1.0);
    q += off * p.goal_radius * 0.9;
    if (!p.world->motion_free(q, q, radius)) continue;
    std::vector<double> pose(q.data(), q.data() + d);
    pose.push_back(rng.uniform(-std::numbers::pi, std::numbers::pi));
    if (policy.rest_roots) {
      // A model that reaches rest exactly (the bicycle's control limiting stops it within a
      // step) roots its backward trees at rest: the trajectory then ends standing. One that
      // cannot turn in place grows a backward tree behind its root's heading, so of a few
      // random headings the one with the most room 1 m behind is kept (a root backing into a
      // corner grew 360k nodes there: docs/MEASUREMENTS.md).
      double best = -1e300;
      for (int k = 0; policy.heading_aware && k < 8; ++k) {
        const double h = k == 0 ? pose.back() : rng.uniform(-std::numbers::pi, std::numbers::pi);
        const Vec3 behind = q - Vec3(std::cos(h), std::sin(h), 0.0);
        const double room = std::min(p.world->clearance(behind), p.world->clearance(0.5 * (q + behind)));
        if (room > best) {
          best = room;
          pose.back() = h;
        }
      }
      return p.model->rest_state(pose);
    }
    State s = p.model->rest_state(pose);
    Control z(p.model->control_dim());
    z[0] = rng.uniform(0.5, 0.9);
    for (int i = 1; i < z.size(); ++i) z[i] = rng.uniform(0.4, 0.6);
    const Control u = p.model->control_from_unit(z);
    for (int k = 0; k < 15; ++k) s = p.model->step(s, u);
    for (int i = 0; i < d; ++i) s[i] = q[i];
    return s;
  }
  return std::nullopt;
}

// The paper's kinematic gate, extended to velocities: cheap tests that reject pairs no
// short bridge can join. Returns a score (lower is easier to bridge), or a negative value
// when the pair is rejected. For a model that moves along its heading only (not holonomic)
// the target must lie ahead, and the lateral offset and heading change must be small
// relative to the distance ahead: a car cannot step sideways, and the bridge solver wastes
// its time on such pairs.
double kinematic_gate(const MotionModel& m, bool holonomic, const State& f, const State& b, double max_dist) {
  const Vec3 pf = m.position(f), pb = m.position(b);
  const double d = (pb - pf).norm();
  if (d > max_dist) return -1.0;
  const int h = m.heading_index();
  const double dh = std::abs(wrap(b[h] - f[h]));
  double dvel = 0.0;
  for (int i : m.velocity_indices()) dvel = std::max(dvel, std::abs(b[i] - f[i]));
  // Velocities (speed, yaw rate, steering angle) must nearly match already: the rate limits
  // leave a 1-2 s bridge little room to change them and still meet the pose.
  if (dvel > 0.3) return -1.0;
  if (holonomic) return dh > 1.2 ? -1.0 : d + 0.5 * dh + dvel;
  const double c = std::cos(f[h]), sn = std::sin(f[h]);
  const double ahead = c * (pb[0] - pf[0]) + sn * (pb[1] - pf[1]);
  const double side = -sn * (pb[0] - pf[0]) + c * (pb[1] - pf[1]);
  if (ahead < 0.05) return -1.0;
  const double lateral = std::abs(side) / ahead, turn = dh / ahead;
  if (lateral > 0.6 || dh > 0.9) return -1.0;
  return lateral + 0.5 * turn + dvel;
}

// A target for the next window, and the radius within which reaching it counts as arrival.
Vec3 sample_target(Search& s, Worker& w, double& arrival) {
  const Problem& p = s.problem;
  arrival = 0.0;
  const double u = w.rng.uniform();
  if (u < s.params.goal_bias) {
    if (w.dir == Direction::Forward) {
      arrival = p.goal_radius * (1.0 - 1e-6);
      return p.goal;
    }
    return p.model->position(p.start_state());
  }
  // With backward_connects a forward tree grows as BOW's one tree does: the backward trees
  // aim at it, not it at them.
  const bool aims = w.dir == Direction::Backward || !s.params.backward_connects;
  if (aims && u < s.params.goal_bias + s.params.connect_bias) {
    // Steer at a random node of a random opposite tree (reading its size is racy but only
    // picks an index that exists: trees never shrink).
    std::vector<Worker*> others;
    for (auto& o : s.workers)
      if (o->dir != w.dir) others.push_back(o.get());
    if (!others.empty()) {
      Worker* o = others[static_cast<std::size_t>(w.rng.below(static_cast<int>(others.size())))];
      std::shared_lock lock(o->tree.mutex());
      const int n = o->tree.size();
      if (n > 0) return o->tree.position(w.rng.below(n));
    }
  }
  const Aabb& b = p.world->bounds();
  Vec3 q;
  for (int i = 0; i < 3; ++i) q[i] = i < p.world->dimension() ? w.rng.uniform(b.min[i], b.max[i]) : 0.0;
  return q;
}

// How much connecting one window's new states may cost. Bridges are costly, so a window gets
// a few attempts (more with an exact steering function: a few hundred steps each, no
// Jacobians); gate calls are cheap one by one but not by the thousand where trees overlap,
// so they have a budget too (docs/MEASUREMENTS.md, "What connecting costs").
struct ConnectBudget {
  explicit ConnectBudget(bool exact) : attempts(exact ? 6 : 3), tries_per_tree(exact ? 3 : 2) {}
  int attempts;
  int tries_per_tree;  // bridges tried per new state and opposite tree
  int gate_calls = 384;
};

// The nodes of tree o near `pos` that pass the gate with `query` (a state of a forward tree
// when query_forward, else of a backward one), easiest first, in w.candidates (w: the worker
// doing the work, whose scratch and counters these are). Scored under o's read lock, which is
// then released.
void gather_candidates(Search& s, Worker& w, const Worker& o, const State& query, bool query_forward, const Vec3& pos,
                       int cells, ConnectBudget& budget) {
  const MotionModel& m = *s.problem.model;
  const SteeringFunction* steering = s.policy.steering;
  w.candidates.clear();
  long calls = 0;
  {
    std::shared_lock lock(o.tree.mutex());
    o.tree.for_each_near(pos, cells, [&](int j) {
      const State& theirs = o.tree.node(j).state;
      const State& f = query_forward ? query : theirs;
      const State& b = query_forward ? theirs : query;
      const double score = steering ? ((m.position(f) - m.position(b)).norm() <= s.connect_radius ? steering->score(f, b) : -1.0)
                                    : kinematic_gate(m, s.policy.holonomic, f, b, s.connect_radius);
      ++w.gate_calls;
      ++calls;
      if (score >= 0.0)
        w.candidates.push_back({score, j, o.tree.position(j)});
      else
        ++w.gate_rejections;
      return --budget.gate_calls > 0;
    });
  }
  s.gate_calls += calls;
  s.gate_passes += static_cast<long>(w.candidates.size());
  std::sort(w.candidates.begin(), w.candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score < b.score : a.node < b.node;
  });
}

// The controls from the start to node i of forward tree fw, under its lock: its prefix (a tree
// rooted mid-way) and its own controls.
std::vector<Control> forward_controls(const Worker& fw, int i) {
  std::shared_lock lock(fw.tree.mutex());
  std::vector<Control> c = fw.prefix;
  const std::vector<Control> own = fw.tree.controls_along(i);
  c.insert(c.end(), own.begin(), own.end());
  return c;
}

// Bridges node fi (state f) of forward tree fw to node bj of backward tree bw and, when the
// bridge is free and the whole answer passes its checks, offers it; w is the worker doing the
// work (one of the two). Returns whether a solution was offered.
bool try_bridge(Search& s, Worker& w, const Worker& fw, int fi, const State& f, const Worker& bw, int bj) {
  const MotionModel& m = *s.problem.model;
  ++w.connection_attempts;
  State b;
  std::vector<Control> back_controls;
  {
    std::shared_lock lock(bw.tree.mutex());
    b = bw.tree.node(bj).state;
    back_controls = bw.tree.controls_along(bj);
  }
  const SteeringFunction* steering = s.policy.steering;
  std::optional<Bridge> bridge;
  bool free = false;
  if (steering) {
    SteeredBridge steered = steer_free(s.problem, *steering, f, b, s.radius, w.bridges);
    if (steered.tried == 0) return false;  // turned down on its preview
    free = steered.free.has_value();
    bridge = free ? std::move(steered.free) : std::move(steered.blocked);
  } else {
    bridge = solve_bridge_auto(m, f, b, BridgeOptions{}, w.bridges);
    free = bridge && robot_path_free(s.problem, bridge->states, s.radius);
  }
  ++s.bridge_attempts;
  if (bridge) ++s.bridges_joined;
  ConnectionEvent ev{w.id, fw.id, bw.id, m.position(f), m.position(b), false, -1.0, {}};
  if (bridge) {
    ev.bridge_error = bridge->error;
    if (s.request.observer)
      for (const auto& st : bridge->states) ev.bridge.push_back(m.position(st));
    if (free) {
      std::vector<Control> controls = forward_controls(fw, fi);
      controls.insert(controls.end(), bridge->controls.begin(), bridge->controls.end());
      controls.insert(controls.end(), back_controls.begin(), back_controls.end());
      std::string why;
      if (auto t = assemble_solution(s.problem, std::move(controls), &why)) {
        ev.accepted = true;
        if (s.request.observer) s.request.observer->on_connection(ev);
        s.offer(std::move(*t), "bridge");
        return true;
      }
      s.reject(why);
    }
  }
  if (s.request.observer) s.request.observer->on_connection(ev);
  return false;
}

// Node j's state, read under its tree's lock (another worker may be growing it).
State state_of(const Worker& o, int j) {
  std::shared_lock lock(o.tree.mutex());
  return o.tree.node(j).state;
}

// Up to tries_per_tree of w.candidates (nodes of tree o near pos) bridged to query, a state
// of worker q's tree at node qi, within the budget. Returns whether a solution was offered.
bool bridge_candidates(Search& s, Worker& w, const Worker& q, int qi, const State& query, const Vec3& pos, const Worker& o,
                       ConnectBudget& budget) {
  const bool query_forward = q.dir == Direction::Forward;
  int tried = 0;
  for (std::size_t c = 0; c < w.candidates.size() && tried < budget.tries_per_tree && budget.attempts > 0; ++c) {
    // The spatial hash reaches across walls and floors, and a shooting bridge runs about
    // straight: a pair without line of sight is skipped before the costly solve. Not with
    // a steering function, whose bridges are cheap and curve round corners.
    if (!s.policy.steering && !s.problem.world->motion_free(pos, w.candidates[c].position, s.radius)) {
      ++w.sight_rejections;
      continue;
    }
    ++tried;
    --budget.attempts;
    const int j = w.candidates[c].node;
    if (query_forward ? try_bridge(s, w, q, qi, query, o, j) : try_bridge(s, w, o, j, state_of(o, j), q, qi)) return true;
  }
  return false;
}

constexpr int kConnectStride = 3;  // every third new state is looked up (states are 0.1 s apart)

int hash_rings(const Search& s) { return std::max(1, static_cast<int>(std::ceil(s.connect_radius / s.cell))); }

// Tries to join the new nodes of worker w to the opposite trees: every third new state,
// newest first, each against the gated neighbours of each opposite tree, within the window's
// budget.
void try_connections(Search& s, Worker& w, int first_new, int last_new) {
  ConnectBudget budget(s.policy.steering != nullptr);
  const int cells = hash_rings(s);
  for (int i = last_new; i >= first_new && budget.attempts > 0 && budget.gate_calls > 0 && !s.stop; i -= kConnectStride) {
    const State mine = w.tree.node(i).state;
    const Vec3 pos = w.tree.position(i);
    for (auto& optr : s.workers) {
      Worker& o = *optr;
      if (o.dir == w.dir) continue;
      gather_candidates(s, w, o, mine, w.dir == Direction::Forward, pos, cells, budget);
      if (bridge_candidates(s, w, w, i, mine, pos, o, budget)) return;
    }
  }
}

// backward_connects: backward worker w looks up the forward trees' nodes added since it last
// looked in its own tree (every third, newest first, within a window's budget), so that the
// forward workers spend no time on connecting and grow as BOW's one tree does.
void try_forward_connections(Search& s, Worker& w) {
  if (w.cursors.size() < s.workers.size()) w.cursors.resize(s.workers.size());
  const int cells = hash_rings(s);
  for (auto& fptr : s.workers) {
    Worker& f = *fptr;
    if (f.dir != Direction::Forward || &f == &w) continue;
    Worker::Cursor& cursor = w.cursors[static_cast<std::size_t>(f.id)];
    const int generation = f.generation.load();
    int last;
    {
      std::shared_lock lock(f.tree.mutex());
      last = f.tree.size() - 1;
    }
    if (cursor.generation != generation) cursor = {generation, 0};
    ConnectBudget budget(s.policy.steering != nullptr);
    for (int i = last; i >= cursor.next && budget.attempts > 0 && budget.gate_calls > 0 && !s.stop; i -= kConnectStride) {
      State theirs;
      Vec3 pos;
      {
        std::shared_lock lock(f.tree.mutex());
        theirs = f.tree.node(i).state;
        pos = f.tree.position(i);
      }
      gather_candidates(s, w, w, theirs, true, pos, cells, budget);
      if (bridge_candidates(s, w, f, i, theirs, pos, w, budget)) return;
    }
    cursor.next = last + 1;
  }
}

// Adds states[1..count] (reached by controls[0..count)) under `parent` as one chain and
// streams it. A forward chain that enters the goal region is offered as a solution once its
// replay passes every check.
// Returns false when the search is over (a solution was offered).
bool add_chain(Search& s, Worker& w, int parent, const std::vector<State>& states, const std::vector<Control>& controls,
               int count) {
  const MotionModel& m = *s.problem.model;
  EdgeEvent& edges = w.edges;
  if (s.request.observer) {
    edges.worker = w.id;
    edges.direction = w.dir;
    edges.parent_node = parent;
    edges.parent_position = w.tree.position(parent);
    edges.positions.clear();
  }
  for (int k = 1; k <= count; ++k) {
    const State& state = states[static_cast<std::size_t>(k)];
    const Vec3 p = m.position(state);
    parent = w.tree.add(parent, state, controls[static_cast<std::size_t>(k - 1)], p);
    if (s.request.observer) edges.positions.push_back(p);
    if (w.dir == Direction::Forward && reaches_goal(s.problem, state)) {
      std::string why;
      if (auto sol = assemble_solution(s.problem, forward_controls(w, parent), &why)) {
        if (s.request.observer) s.request.observer->on_edges(edges);
        s.offer(std::move(*sol), "forward");
        return false;
      }
      ++w.rejected_solutions;
      s.reject(why);
    }
  }
  if (s.request.observer) s.request.observer->on_edges(edges);
  return true;
}

// A preview to the goal state that ends farther off it than this (m or rad, in any component)
// is not solved: Newton would move the bridge far from the preview that was checked for walls,
// and by a goal among obstacles such bridges sweep them (car1_v0's parking with one worker:
// 750 of 765 solved bridges did, 2.0M of its 2.1M simulated steps; docs/MEASUREMENTS.md).
// Between trees, in the open, they often do not: there every preview is solved.
constexpr double kMaxGoalPreviewError = 1.0;

// A goal that is a whole state, with a model that steers exactly: a forward tree's new nodes
// near the goal (every third, newest first, two tries a window, in sight of the goal) are
// steered straight to it, as a one-node backward tree would be bridged. BOW (one tree) then
// reaches such goals too. Returns false when the search is over (a solution was offered).
bool steer_to_goal_state(Search& s, Worker& w, int first_new, int last_new) {
  const Problem& p = s.problem;
  const SteeringFunction* steering = s.policy.steering;
  if (!p.goal_state || !steering || w.dir != Direction::Forward || !s.params.goal_steering) return true;
  int tries = 2;
  for (int i = last_new; i >= first_new && tries > 0 && !s.stop; i -= 3) {
    const Vec3 pos = w.tree.position(i);
    if ((pos - p.goal).norm() > s.connect_radius || !p.world->motion_free(pos, p.goal, p.robot_radius)) continue;
    const State f = w.tree.node(i).state;
    if (steering->score(f, p.goal_state->state) < 0.0) continue;
    --tries;
    ++w.connection_attempts;
    const SteeredBridge bridge = steer_free(p, *steering, f, p.goal_state->state, s.radius, w.bridges,
                                            {.max_preview_error = kMaxGoalPreviewError});
    if (!bridge.free) {
      ++w.goal_jumps_missed;
      continue;
    }
    std::vector<Control> controls = forward_controls(w, i);
    controls.insert(controls.end(), bridge.free->controls.begin(), bridge.free->controls.end());
    std::string why;
    if (auto t = assemble_solution(p, std::move(controls), &why)) {
      s.offer(std::move(*t), "steered to the goal state");
      return false;
    }
    ++w.rejected_solutions;
    s.reject(why);
  }
  return true;
}

// Whether connecting may take more of worker w's time: at most a third, since a worker that
// stops growing stops finding better pairs too (docs/MEASUREMENTS.md, "What connecting
// costs"). Deterministic runs count work (bridge steps, gate calls at five steps' worth,
// against rollout steps), not seconds, so that the machine's load cannot change the plan.
bool may_connect(const Search& s, const Worker& w) {
  return s.params.deterministic
             ? static_cast<double>(w.bridges.steps + 5 * w.gate_calls) <= 0.5 * static_cast<double>(w.stats.rollout.steps)
             : w.times.connect_s <= 0.5 * (w.times.window_s + w.times.sample_s);
}

// Looks for bridges from worker w's new nodes first_new..last_new (none: -1, 0) within its
// share of time. With backward_connects a forward worker leaves this to the backward ones,
// which also look up the forward trees' new nodes.
void connect_new_nodes(Search& s, Worker& w, int first_new, int last_new) {
  const bool forward = w.dir == Direction::Forward;
  const bool scan_forward = !forward && s.params.backward_connects;
  if ((forward && s.params.backward_connects) || (first_new > last_new && !scan_forward) || s.stop || !may_connect(s, w)) return;
  const auto t = Clock::now();
  if (first_new <= last_new) try_connections(s, w, first_new, last_new);
  if (scan_forward && !s.stop) try_forward_connections(s, w);
  w.times.connect_s += seconds_since(t);
}

// A forward tree has progressed when one of its nodes is this much nearer the goal on the
// field than any before (m).
constexpr double kProgressStep = 0.25;

// Records the progress on the field of forward worker w's nodes from `first` on.
void note_progress(const Search& s, Worker& w, int first) {
  if (!s.to_goal || w.dir != Direction::Forward) return;
  for (int k = first; k < w.tree.size(); ++k) {
    const double c = s.to_goal->at(w.tree.position(k));
    if (c < CostToGo::kUnreachable && (w.best_field == CostToGo::kUnreachable || c <= w.best_field - kProgressStep)) {
      w.left_root = w.left_root || w.best_field < CostToGo::kUnreachable;
      w.best_field = c;
      w.progress_window = w.stats.windows;
    }
  }
}

// Whether forward car worker w's windows have stalled: car_lattice_stall windows without
// progress on the field, or car_lattice_root_stall while the tree has never got past its
// first window's reach (its start faces into a pocket: intel's with the bicycle). It then
// grows by its lattice until it progresses again, or for at most kLatticePhase expansions:
// its lattice grows from the root, and may not overtake windows that got far before they
// stalled (car1_v0's kink with one worker: 28k expansions without progress). The next phase
// carries on with the same frontier.
constexpr long kLatticePhase = 1000;
// A phase for a tree that never left its root is shorter, and comes back after
// car_lattice_root_stall more windows: where the windows were about to turn round by
// themselves (our bugtrap with the bicycle) a long phase only delays them.
constexpr long kRootLatticePhase = 250;
bool stalled(const Search& s, const Worker& w) {
  if (!w.lattice || !s.to_goal) return false;
  const BowParams& bp = s.params;
  int after = bp.car_lattice_stall;  // 0: no stall
  if (!w.left_root && bp.car_lattice_root_stall > 0 && (after == 0 || bp.car_lattice_root_stall < after))
    after = bp.car_lattice_root_stall;
  return after > 0 && w.stats.windows - w.progress_window >= after;
}

// What every growth but a window's does with the nodes it added to forward tree w from
// first_new on: the guide and the progress learn of them, they steer to the goal state, and
// they look for bridges.
void take_in(Search& s, Worker& w, int first_new) {
  if (w.guide)
    for (int k = first_new; k < w.tree.size(); ++k) w.guide->add(k, w.tree.node(k).state, w.tree.position(k));
  note_progress(s, w, first_new);
  if (!steer_to_goal_state(s, w, first_new, w.tree.size() - 1)) return;
  if (s.stop || w.tree.size() == first_new) return;
  connect_new_nodes(s, w, first_new, w.tree.size() - 1);
}

// Grows a forward car tree by one lattice expansion (lattice_frontier.hpp) and looks for
// connections from what it added. False when the lattice is exhausted.
bool grow_lattice(Search& s, Worker& w) {
  auto t = Clock::now();
  const int first_new = w.tree.size();
  bool more = w.lattice->expand(w.tree, w.stats.rollout, [&](int parent, const Rollout& r, int count) {
    const int first = w.tree.size();
    w.lattice_nodes += count;
    return add_chain(s, w, parent, r.states, r.controls, count) ? first : -1;
  });
  w.times.window_s += seconds_since(t);
  take_in(s, w, first_new);
  return more;
}

// A start that faces farther than this (rad) from the field's way ahead needs a U-turn before
// anything: its tree turns round before its first window. Nearer a right angle the windows
// turn by themselves (the paper's clutter-1 and clutter-2 with the bicycle face 1.6 and 1.9
// rad away in the open; turning round there lengthened their answers by 4-7 s).
constexpr double kTurnRoundAtStart = 2.0;

// A forward car tree whose start faces away from the way out tries, before its first window,
// to turn round in one steered bridge from its root (turn_round.hpp). Whether it turned.
bool try_turn_round(Search& s, Worker& w) {
  w.turn_round_tried = true;
  if (!s.params.car_turn_round || !s.policy.steering || !s.to_goal || !w.guide) return false;
  if (!(w.guide->turn_left(w.tree.node(0).state, w.tree.position(0)) > kTurnRoundAtStart)) return false;
  const auto t = Clock::now();
  auto r = turn_round(s.problem, *s.policy.steering, *s.to_goal, w.tree.node(0).state, s.radius, s.guide_ahead,
                      w.bridges);
  w.times.window_s += seconds_since(t);
  if (!r) return false;
  w.turned_round_at_window = w.stats.windows;
  const int first_new = w.tree.size();
  if (add_chain(s, w, 0, r->bridge.states, r->bridge.controls, static_cast<int>(r->bridge.controls.size())))
    take_in(s, w, first_new);
  return true;
}

// A backward worker whose trees' bridges do not close (adaptive_split: as for the unicycle,
// whose shooting bridges almost never meet pose and velocity at once) costs a core and gives
// nothing: it starts over as one more forward tree from the start, racing the first. Decided
// by counts, not time, so deterministic runs stay so.
void turn_forward(Search& s, Worker& w) {
  const Problem& p = s.problem;
  const MotionModel& m = *p.model;
  // Where the new tree starts: the start, or (split_from_frontier) the first forward tree's
  // node with the least path left on the field, so that it does not start 40-odd windows
  // behind the tree it races, with that node's controls from the start as its prefix.
  State root = p.start_state();
  std::vector<Control> prefix;
  const Worker* ahead = nullptr;
  for (const auto& o : s.workers)
    if (o.get() != &w && o->dir == Direction::Forward) {
      ahead = o.get();
      break;
    }
  if (s.params.split_from_frontier && ahead && s.to_goal) {
    int best = -1;
    {
      std::shared_lock lock(ahead->tree.mutex());
      double best_cost = CostToGo::kUnreachable;
      // By position only: which nodes have retired is the owner's to know (it writes that
      // without the lock).
      for (int i = 0; i < ahead->tree.size(); ++i) {
        const double c = s.to_goal->at(ahead->tree.position(i));
        if (c < best_cost) best_cost = c, best = i;
      }
    }
    if (best >= 0) {  // a forward tree only grows, so the node is still there
      root = state_of(*ahead, best);
      prefix = forward_controls(*ahead, best);
    }
  }
  w.tree.reset(Direction::Forward);
  {
    std::unique_lock lock(w.tree.mutex());
    w.prefix = std::move(prefix);
  }
  w.start_growing(p, s.params, s.policy, s.radius, Direction::Forward, s.to_goal.get());
  w.tree.add_root(root, m.position(root));
  if (s.to_goal) {
    w.guide.emplace(*s.to_goal, m, s.guide_ahead, false);
    w.guide->add(0, root, m.position(root));
    w.guided_front = CostToGo::kUnreachable;
    w.guided_progressed = false;
  }
  w.turned_forward_at = w.stats.windows;
  ++w.generation;
  w.dir = Direction::Forward;
}

bool bridges_do_not_close(const Search& s) {
  // A goal that is a whole state is reached only through a tree rooted there (or a steered
  // connection to it): the backward tree is never given up.
  if (!s.params.adaptive_split || s.problem.goal_state) return false;
  // Four bridges tried and none joined; or the trees met (two thousand pairs near enough
  // to look at) and not one pair was close enough in heading and velocity to try.
  return (s.bridge_attempts.load() >= 4 && s.bridges_joined.load() == 0) ||
         (s.gate_calls.load() >= 2000 && s.gate_passes.load() == 0);
}

// One iteration of worker w: sample, extend by one BOW window, look for the goal and for
// connections.
void iterate(Search& s, Worker& w) {
  ++w.iterations;
  if (s.request.gate) {
    s.request.gate->before_window(w.id);
    if (s.should_stop()) return;
  }
  if (!w.turn_round_tried && w.lattice && w.tree.size() == 1 && try_turn_round(s, w)) return;
  if (stalled(s, w)) {
    if (w.phase_expansions++ == 0) {
      ++w.lattice_phases;
      if (w.first_lattice_window < 0) w.first_lattice_window = w.stats.windows;
    }
    if (w.phase_expansions <= (w.left_root ? kLatticePhase : kRootLatticePhase) && grow_lattice(s, w)) return;
    w.progress_window = w.stats.windows;  // the phase is over: the windows' turn again
  }
  w.phase_expansions = 0;
  const MotionModel& m = *s.problem.model;
  auto t = Clock::now();
  const bool car = s.policy.heading_aware;
  const bool back = w.dir == Direction::Backward;
  const int h = m.heading_index();
  const double car_turn = s.policy.approach_turn;
  double arrival = 0.0;
  Vec3 target;
  int near = -1;
  // A guided window: the best node by the cost-to-go, steering at the field's way ahead.
  double guided_from = CostToGo::kUnreachable;
  const CostToGo* field = nullptr;  // guided windows judged by the field's progress
  if (w.guide && (w.rng.uniform() < s.params.guided_share || w.guided_progressed) &&
      (near = w.guide->best(w.tree)) >= 0) {
    ++w.guided_windows;
    const Vec3& from = w.tree.position(near);
    guided_from = w.guide->cost(w.tree.node(near).state, from);
    target = w.guide->target(from);
    // Judged on the field: a state in the tree's target region reads 0, and arrives.
    if (s.params.guided_reward) {
      field = &w.guide->field();
      arrival = 1e-9;
    } else if (!back && w.guide->field().at(from) <= s.guide_ahead) {
      target = s.problem.goal;
      arrival = s.problem.goal_radius * (1.0 - 1e-6);
    }
  } else {
    near = -1;
    target = sample_target(s, w, arrival);
    // Steering at the goal, the node is the one nearest a point scattered around it (up to
    // 2 m off), not nearest the goal itself: approaches from several sides get their turn.
    Vec3 from_here = target;
    if (arrival > 0.0) {
      for (int i = 0; i < s.problem.world->dimension(); ++i) from_here[i] += w.rng.uniform(-1.0, 1.0) * 2.0;
    }
    if (car && car_turn > 0.0) {
      // A model that cannot turn in place starts from a node that faces the target: the
      // nearest one often faces away, and its windows circle or hit walls.
      near = w.tree.nearest_by(from_here, [&](int i, double d) {
        return car_approach_cost(w.tree.node(i).state, h, w.tree.position(i), from_here, d, car_turn, back);
      });
    } else {
      near = w.tree.nearest(from_here);
    }
  }
  if (near < 0 && w.dir == Direction::Backward && car) {
    // Every node retired: a car's backward tree starts over from a new root in the goal
    // region (the tree may hold several; each branch still ends in the goal region).
    if (auto g = sample_goal_state(s.problem, s.policy, w.rng, s.radius)) {
      near = w.tree.add_root(*g, m.position(*g));
      if (w.guide) w.guide->add(near, *g, m.position(*g));
    }
  }
  w.times.sample_s += seconds_since(t);
  // Every node retired: a forward car tree grows by its lattice until that is exhausted,
  // then (as any other tree) keeps trying from its root.
  if (near < 0 && w.lattice && grow_lattice(s, w)) return;
  if (near < 0) near = 0;

  t = Clock::now();
  const WindowResult res =
      w.window->run(w.tree.node(near).state, target, w.rng, w.stats, s.request.observer, w.id, arrival, field);
  w.times.window_s += seconds_since(t);
  if (!res.ok || res.commit < 1) {
    if (guided_from < CostToGo::kUnreachable) {
      w.guide->record_failure(w.tree.position(near));
      w.guided_progressed = false;
    }
    ++w.failed_windows;
    w.tree.record_failure(near);
    connect_new_nodes(s, w, 0, -1);  // the forward trees' new nodes still get looked up
    return;
  }
  const Rollout& r = w.window->rollout(res.chosen);
  const int first_new = w.tree.size();
  t = Clock::now();
  if (!add_chain(s, w, near, r.states, r.controls, res.commit)) return;
  note_progress(s, w, first_new);
  if (!steer_to_goal_state(s, w, first_new, w.tree.size() - 1)) return;
  // A guided window that gains too little on the field counts against its node, or the best
  // node, stuck against a wall, would win every guided window; and its nodes do not join the
  // frontier, or they would win next (one plateau of nearly equal nodes floods it).
  // Unguided windows' nodes join it: exploring is how a tree leaves a dead end.
  if (w.guide) {
    double best = CostToGo::kUnreachable;
    for (int k = first_new; k < w.tree.size(); ++k) best = std::min(best, w.guide->cost(w.tree.node(k).state, w.tree.position(k)));
    const bool guided = guided_from < CostToGo::kUnreachable;
    const bool progressed = best <= guided_from - 0.1 * m.dt() * res.commit * s.policy.max_speed;
    if (guided) {
      // The streak goes on while the tree's front advances: gaining on the window's own node
      // is not enough (a window may loop back to where it began, beside nodes that failed).
      w.guided_progressed = s.params.guided_streak > 0.0 && !s.problem.goal_state &&
                            best <= w.guided_front - s.params.guided_streak * m.dt() * res.commit * s.policy.max_speed;
      if (!progressed) {
        w.tree.record_failure(near);
        w.guide->record_failure(w.tree.position(near));
      }
    }
    w.guided_front = std::min(w.guided_front, best);
    if (progressed || !guided)
      for (int k = first_new; k < w.tree.size(); ++k) w.guide->add(k, w.tree.node(k).state, w.tree.position(k));
  }
  w.times.grow_s += seconds_since(t);
  // A goal-directed window that did not arrive counts against its node: the node nearest
  // the goal is often one that passes it too fast or at the wrong heading, and choosing it
  // again and again (it stays nearest) starves every other approach.
  if (arrival > 0.0) w.tree.record_failure(near);
  // For a model that cannot turn in place, a window that gets no nearer its target (judged
  // as nodes are chosen, so turning toward it counts) also counts against its node: a corner
  // node's windows always find some motion, and without this it wins every later window
  // (docs/MEASUREMENTS.md, "Turning counts as progress").
  else if (car && s.params.car_retire_no_progress) {
    const State& e = r.states[static_cast<std::size_t>(res.commit)];
    const Vec3& p0 = w.tree.position(near);
    const Vec3 p1 = m.position(e);
    const double before = car_approach_cost(w.tree.node(near).state, h, p0, target, (target - p0).norm(), car_turn, back);
    const double after = car_approach_cost(e, h, p1, target, (target - p1).norm(), car_turn, back);
    if (after >= before - 0.1 * m.dt() * res.commit) w.tree.record_failure(near);
  }
  if (w.dir == Direction::Backward && bridges_do_not_close(s)) {
    turn_forward(s, w);
    return;
  }
  connect_new_nodes(s, w, first_new, w.tree.size() - 1);
}

nlohmann::json worker_stats(const Worker& w) {
  return {{"worker", w.id},
          {"direction", to_string(w.dir)},
          {"tree_size", w.tree.size()},
          {"windows", w.stats.windows},
          {"failed_windows", w.failed_windows},
          {"rollouts", w.stats.rollout.rollouts},
          {"rollout_steps", w.stats.rollout.steps},
          {"gp_evaluations", w.stats.gp_evaluations},
          {"aimed_commits", w.stats.aimed_commits},
          {"collision_checks", w.stats.rollout.collision_checks},
          {"connection_attempts", w.connection_attempts},
          {"gate_rejections", w.gate_rejections},
          {"sight_rejections", w.sight_rejections},
          {"bridges_solved", w.bridges.solved},
          {"bridge_steps", w.bridges.steps},
          {"bridge_previews_rejected", w.bridges.preview_rejections},
          {"rejected_solutions", w.rejected_solutions},
          {"goal_jumps_missed", w.goal_jumps_missed},
          {"lattice_expansions", w.lattice ? w.lattice->expansions() : 0},
          {"lattice_nodes", w.lattice_nodes},
          {"lattice_phases", w.lattice_phases},
          {"first_lattice_window", w.first_lattice_window},
          {"turned_round_at_window", w.turned_round_at_window},
          {"guided_windows", w.guided_windows},
          {"turned_forward_at_window", w.turned_forward_at},
          {"prefix_steps", w.prefix.size()},
          {"time_s", {{"sample", w.times.sample_s}, {"window", w.times.window_s}, {"connect", w.times.connect_s}, {"grow", w.times.grow_s}}}};
}

// Every number in v, at any depth, set to 0.
void zero_numbers(nlohmann::json& v) {
  if (v.is_object())
    for (auto& x : v) zero_numbers(x);
  else if (v.is_number())
    v = 0;
}

// The stats of a worker that was never made, shaped as `made` (a made worker's): every
// count zero.
nlohmann::json unstarted_worker_stats(const nlohmann::json& made, int id, Direction d) {
  nlohmann::json j = made;
  zero_numbers(j);
  j["worker"] = id;
  j["direction"] = to_string(d);
  j["turned_forward_at_window"] = -1;
  j["first_lattice_window"] = -1;
  j["turned_round_at_window"] = -1;
  return j;
}

}  // namespace

std::vector<PlannerInfo> bow_planner_infos() {
  auto info = [](bool one_tree) {
    PlannerInfo i;
    i.name = one_tree ? "bow" : "bowconnect";
    i.description = one_tree ? "BOW: one forward tree steered by Bayesian optimisation over windows"
                             : "BOWConnect: parallel forward and backward BOW trees, joined by a boundary-value bridge";
    i.supports_gate = true;
    i.observable = true;
    i.params = bow_param_table().specs();
    i.make = [one_tree](const ParamValues& values, const std::string& field) -> std::unique_ptr<Planner> {
      return std::make_unique<BowConnectPlanner>(one_tree, parse_bow_params(values, field));
    };
    return i;
  };
  return {info(false), info(true)};
}

PlanResult BowConnectPlanner::solve(const PlanRequest& req) {
  const Problem& p = *req.problem;
  const BowParams& params = params_;
  int n = params.workers > 0 ? params.workers : std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
  if (one_tree_) n = 1;

  // First touches of fresh pages cost about 10 us each on our VMs: counted for the stats.
  rusage ru0;
  getrusage(RUSAGE_THREAD, &ru0);
  Search s(p, params, req);
  const double cell = std::max(p.robot_radius, 0.15);
  s.connect_radius = params.connect_radius > 0 ? params.connect_radius : std::max(1.0, 3.0 * cell);
  // Hash cells of half the connection radius, not the paper's robot radius: a connection query
  // then visits 125 (3-D) or 25 (2-D) cells instead of up to 1331 mostly empty ones. Models
  // that cannot turn in place keep robot-radius cells, the size car_cell_cap was tuned at.
  s.cell = s.policy.heading_aware ? cell : std::max(cell, 0.5 * s.connect_radius);
  const double coarse = std::max(1.0, 6.0 * cell);

  // Trees: one a worker, but a lone worker facing a goal state grows a backward tree rooted
  // there too, taking turns window by window on its one thread: only such a tree (or a jump
  // steered to the goal state) reaches it. Not where the model's steering joins only states
  // at rest: then nothing bridges the trees, and the forward tree's jumps to the goal state
  // are all there is.
  // The paper's half-and-half split of workers (backward_share 0.5): two forward trees race
  // faster on most problems but are less robust (docs/MEASUREMENTS.md, "Forward and
  // backward workers").
  auto forward_of = [&params](int k) {
    return std::max(1, k - static_cast<int>(std::floor(params.backward_share * k + 1e-9)));
  };
  // Whether the model's steering (when it has one) can bridge a backward tree's moving states.
  const bool steers_to_moving = s.policy.steering && s.policy.steering->reaches_moving_states();
  const bool bridgeable = !s.policy.steering || steers_to_moving;
  // (Two forward trees taking turns on one thread would only halve each other.)
  const bool lone_backward = n == 1 && !one_tree_ && p.goal_state && params.lone_worker_backward_tree &&
                             forward_of(2) == 1 && bridgeable;
  const int trees = lone_backward ? 2 : n;
  // Several workers facing a goal state whose trees the steering cannot bridge (it joins only
  // states at rest): a backward tree's one use would be its root, which the forward trees'
  // jumps reach anyway, so every worker races forward from the start instead.
  const int n_forward = params.race_when_unbridgeable && p.goal_state && !bridgeable ? trees : forward_of(trees);
  Rng root_rng = Rng::for_worker(req.seed, 1000);
  const State start = p.start_state();
  // The forward trees' field first (only as far as the start needs); a backward tree's own
  // (to the start, only as far as the goal) is built by its worker before it grows, so that
  // the forward trees need not wait for it.
  const auto guidance_t0 = Clock::now();
  if (params.guidance) {
    s.to_goal = cost_to_go(p.world, p.goal, p.goal_radius, s.radius, p.model->position(start));
    s.guide_ahead = params.guide_ahead_m > 0 ? params.guide_ahead_m : 0.5 * s.policy.max_speed * params.window_s;
  }
  const double guidance_s = seconds_since(guidance_t0);
  const auto workers_t0 = Clock::now();
  // Worker i with its tree's root (the start, or a state sampled in the goal region), or
  // nullptr when no free root was found near the goal (the worker sits out).
  auto make_worker = [&](int i) -> std::unique_ptr<Worker> {
    const Direction d = i < n_forward ? Direction::Forward : Direction::Backward;
    auto w = std::make_unique<Worker>(i, d, s.cell, p.world->dimension(), coarse, Rng::for_worker(req.seed, i));
    if (s.policy.heading_aware && params.car_cell_cap > 0)
      w->tree.set_selectable_per_cell(params.car_cell_cap, params.car_cell_cap_per_heading, p.model->heading_index());
    if (d == Direction::Forward) {
      w->tree.add_root(start, p.model->position(start));
      if (params.guidance) {
        w->guide.emplace(*s.to_goal, *p.model, s.guide_ahead, false);
        w->guide->add(0, start, p.model->position(start));
      }
    } else {
      auto g = sample_goal_state(p, s.policy, root_rng, s.radius);
      if (!g) return nullptr;
      w->tree.add_root(*g, p.model->position(*g));
    }
    return w;
  };
  s.workers.push_back(make_worker(0));  // forward: n_forward >= 1
  s.workers[0]->start_growing(p, params, s.policy, s.radius, Direction::Forward, s.to_goal.get());
  // The others are made when they join, by worker 0's thread before any other runs, so that a
  // plan ended within stagger_windows (most short ones) costs what BOW's does. Their roots
  // come from root_rng in the same order whenever they are made.
  bool others_made = trees == 1;
  auto make_others = [&] {
    for (int i = 1; i < trees; ++i)
      if (auto w = make_worker(i)) s.workers.push_back(std::move(w));
    others_made = true;
  };
  // What a worker needs to grow that the others never read, made when it joins (on its own
  // thread): its window, and a backward worker's guide. A worker that never joins (the plan
  // ended within stagger_windows) then costs only its tree's root.
  auto prepare = [&s, &p, &params, start](Worker& w) {
    if (!w.window) w.start_growing(p, params, s.policy, s.radius, w.dir, s.to_goal.get());
    if (!params.guidance || w.dir != Direction::Backward || w.guide) return;
    // Stoppable: a plan solved meanwhile should not wait for the rest of this field.
    std::call_once(s.to_start_once, [&] {
      s.to_start = cost_to_go(p.world, p.model->position(start), p.robot_radius, s.radius, p.goal, [&s] { return s.should_stop(); });
    });
    if (!s.to_start) return;  // stopped
    w.guide.emplace(*s.to_start, *p.model, s.guide_ahead, true);
    w.guide->add(0, w.tree.node(0).state, w.tree.position(0));
  };

  double join_s = 0.0;
  const double setup_s = seconds_since(s.t0);
  const double workers_s = seconds_since(workers_t0);
  // Worker 0 grows alone until it has run stagger_windows iterations; then the others join.
  // With stagger_stall (and a goal region: a goal state needs the tree rooted there) it also
  // waits for worker 0 to stall on the field; stagger_windows 0 still starts all at once.
  // With workers of their own (not a lone worker's second tree, which takes half its thread),
  // a goal state that the steering can bridge to is reached through the tree rooted there: it
  // starts with the first rather than after stagger_windows.
  const bool join_at_once = params.goal_state_trees_at_once && n > 1 && p.goal_state && steers_to_moving;
  auto may_join = [&s, &p, &params, &others_made, join_at_once] {
    const Worker& w0 = *s.workers[0];
    if (others_made) return false;
    if (join_at_once) return true;
    // A goal state that worker 0's jumps keep missing (a parking slot between obstacles) is
    // reached through the tree rooted there: waiting out the stagger only delays it.
    if (params.stagger_goal_misses > 0 && w0.goal_jumps_missed >= params.stagger_goal_misses) return true;
    if (w0.iterations < params.stagger_windows) return false;
    return params.stagger_windows == 0 || params.stagger_stall == 0 || p.goal_state || !s.to_goal ||
           w0.stats.windows - w0.progress_window >= params.stagger_stall;
  };
  if (params.deterministic || n == 1) {
    std::size_t prepared = 0;
    while (!s.should_stop())
      for (std::size_t i = 0; i < s.workers.size(); ++i) {
        if (s.should_stop()) break;
        if (i == prepared) prepare(*s.workers[prepared++]);
        iterate(s, *s.workers[i]);
        if (i == 0 && may_join()) make_others();
      }
  } else {
    // Worker 0 on this thread, the others on their own, each kept on its own core when there
    // are enough: a new thread otherwise often starts on its parent's core, and for the few
    // milliseconds a plan lasts both run at half speed (docs/MEASUREMENTS.md, "Cores").
    CoreAffinity cores(n);
    std::vector<std::unique_ptr<WorkerThread>> threads;
    auto start_others = [&] {
      make_others();
      cores.pin(0);
      for (std::size_t i = 1; i < s.workers.size(); ++i) {
        cpu_set_t core;
        threads.push_back(std::make_unique<WorkerThread>(
            [&s, &prepare, i] {
              Worker& w = *s.workers[i];
              prepare(w);
              while (!s.should_stop()) iterate(s, w);
            },
            cores.core_of(static_cast<int>(i), core)));
      }
    };
    Worker& first = *s.workers[0];
    prepare(first);
    while (!s.should_stop()) {
      if (may_join()) start_others();
      iterate(s, first);
    }
    const auto join_t0 = Clock::now();
    for (auto& t : threads) t->finish();
    join_s = seconds_since(join_t0);
  }

  PlanResult out;
  out.stats["workers"] = nlohmann::json::array();
  for (const auto& w : s.workers) out.stats["workers"].push_back(worker_stats(*w));
  // Workers never made (the plan ended before they could join) are listed as they would
  // have started: no windows, no tree.
  for (int i = static_cast<int>(s.workers.size()); !others_made && i < trees; ++i)
    out.stats["workers"].push_back(unstarted_worker_stats(out.stats["workers"][0], i, i < n_forward ? Direction::Forward : Direction::Backward));
  out.stats["deterministic"] = params.deterministic;
  out.stats["guidance_s"] = guidance_s;
  out.stats["setup_s"] = setup_s;
  out.stats["join_s"] = join_s;
  out.stats["workers_s"] = workers_s;
  rusage ru1;
  getrusage(RUSAGE_THREAD, &ru1);
  out.stats["page_faults"] = ru1.ru_minflt - ru0.ru_minflt;  // this (the calling) thread's: set-up and worker 0
  out.stats["bridge_attempts"] = s.bridge_attempts.load();
  out.stats["bridges_joined"] = s.bridges_joined.load();
  out.stats["gate_calls"] = s.gate_calls.load();
  out.stats["gate_passes"] = s.gate_passes.load();
  if (s.solution) {
    out.solved = true;
    out.trajectory = std::move(*s.solution);
    out.first_solution_time_s = s.first_solution_time;
    out.stats["solution"] = s.solution_kind;
    out.stats["goal_shortcut_steps"] = s.shortcut_steps;
  } else {
    const bool cancelled = req.cancel && req.cancel->load();
    out.message = cancelled ? "cancelled" : "no solution within the time limit";
    if (!s.last_reject.empty()) out.stats["last_rejected_solution"] = s.last_reject;
  }
  return out;
}

}  // namespace bowc
