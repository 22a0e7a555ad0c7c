#pragma once
// One BOW candidate: a control held over the window (forward), or steered backwards in time
// (MotionModel::reverse_step), integrated step by step with the collision checks the final
// trajectory will face. Fixed capacity: evaluating a candidate never allocates.
#include <vector>

#include "core/problem.hpp"
#include "plan/direction.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {

inline constexpr int kMaxWindowSteps = 1000;  // window_s <= 10 s at the shortest dt, 0.01 s

struct Rollout {
  // Room for max_steps steps, allocated once: a worker's rollouts are its largest scratch, and
  // a page first touched costs a plan about 10 us on the machines we measure on.
  explicit Rollout(int max_steps = kMaxWindowSteps)
      : states(static_cast<std::size_t>(max_steps) + 1), controls(static_cast<std::size_t>(max_steps)) {}
  int steps = 0;                 // states beyond the origin
  bool collided = false;         // hit an obstacle (or left the map) within the required horizon
  int cut = 0;                   // index (>= 1) of the state closest to the target; 0: no step
  double cut_distance = 0.0;
  double min_margin = 0.0;       // min over the required horizon of clearance - radius (m)
  std::vector<State> states;
  // Forward: states[k+1] = step(states[k], controls[k]). Backward: states[k] = step(states[k+1],
  // controls[k]) — states run back in time.
  std::vector<Control> controls;
};

struct RolloutCounters {
  long rollouts = 0;
  long steps = 0;
  long collision_checks = 0;
};

// Integrates up to `steps` steps from `from` under candidate z (MotionModel::window_control), stopping at the first
// collision. Only a collision within the first `required` steps makes the rollout
// infeasible; later ones just end it (the part that could ever be committed is safe, with
// room to spare). The cut is the state nearest `target`, or, with a cost-to-go field, the
// state of least cost on it (cut_distance is then that cost).
void roll_out(const Problem& problem, Direction dir, const State& from, const Control& z, int steps,
              int required, double radius, const Vec3& target, Rollout& out, RolloutCounters& counters,
              const CostToGo* field = nullptr);

// Carries on a rollout that roll_out() ended at a shorter `steps` (without a collision) up to
// `steps`, exactly as one call with the longer horizon would have; `required` must be the same
// in both calls. The lattice looks at a piece's bins before paying for its lookahead.
void extend_roll_out(const Problem& problem, Direction dir, const Control& z, int steps, int required, double radius,
                     const Vec3& target, Rollout& out, RolloutCounters& counters, const CostToGo* field = nullptr);

}  // namespace bowc
