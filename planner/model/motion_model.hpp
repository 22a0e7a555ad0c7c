#pragma once
// A motion model, after OMPL's split of state space / control space / propagator, folded
// into one small interface because our three robots share everything but their ODE:
//
//   step(s, u)        one step of dt() (0.1 s: classical RK4 for ours) under a zero-order-hold control,
//                     with exactly the saturation laws of docs/MODELS.md;
//   step_back(s1, u)  the state s0 with step(s0, u) == s1 (Newton on the RK4 map), so that
//                     backward trees, replayed forward, reproduce themselves;
//   limits            the named, overridable limits of MODELS.md.
//
// A new model is one new file (a subclass plus a line in model_registry.cpp).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "util/rng.hpp"
#include "util/types.hpp"

namespace bowc {

inline constexpr double kDt = 0.1;  // our models' control period (MODELS.md); a model may declare its own (dt())

class SteeringFunction;  // model/steering.hpp

// What a model can do, declared by the model (as OMPL's canPropagateBackward()): planners
// choose their strategies from these, never from a model's name.
struct ModelCapabilities {
  // Can it change heading without moving? A car cannot: its trees choose window starts by
  // heading as well as distance, keep room per heading in a crowded cell, and leave a pocket
  // by a lattice of full-lock arcs (search/lattice_frontier.hpp).
  bool turns_in_place = true;
  double min_turning_radius_m = 0.0;  // at full steering; 0 for models that turn in place
  bool reverses = false;              // can it drive backwards (a negative speed)?
  // Does it move in any direction whatever its heading (the quadrotor)? Otherwise it moves
  // along its heading only, and a bridge's target must lie ahead of it.
  bool holonomic = false;
  // Does it come to rest exactly within a step (the bicycle's control limiting does)? A
  // velocity lag only approaches rest, so a tree rooted at rest could never grow.
  bool rests_exactly = false;
  // Does step() keep every state within its limits under any admissible control (the lags
  // saturate, the bicycle limits its control)? Otherwise (Dynobench's second-order unicycle)
  // the limits are constraints: window_control() keeps to them, other callers must check.
  bool step_keeps_limits = true;
  double max_speed = 0.0;             // top horizontal speed (m/s): how far a window reaches
  // The fastest it changes heading (rad/s; a car: at top speed and full lock). With
  // max_speed it prices a turn in metres: max_speed / max_turn_rate per radian.
  double max_turn_rate = 0.0;
};

// One named, overridable limit ("v_max", "wheelbase", ...).
struct LimitSpec {
  std::string name;
  double default_value;
  std::string unit;
  std::string description;
  // A bound that may be zero or negative (a lowest speed, -0.5 when reversing is allowed);
  // other limits must be positive.
  bool signed_value = false;
};

// The outcome of inverting one RK4 step.
struct StepBackResult {
  State state;
  double residual;  // max-norm of step(state, u) - target
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;

  virtual std::string_view name() const = 0;
  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;
  virtual int position_dim() const = 0;   // 2 or 3: states[0..position_dim) is the position
  virtual int heading_index() const = 0;  // the yaw component (compared modulo 2 pi)
  virtual std::span<const int> velocity_indices() const = 0;  // zero at rest
  // Angles besides the heading (a trailer's), likewise compared modulo 2 pi.
  virtual std::span<const int> other_angle_indices() const { return {}; }
  // Whether state component i is an angle: the heading or one of other_angle_indices().
  bool is_angle(int i) const;
  // The groups of state components a weighted state distance sums over (core/goal_state.hpp),
  // in Dynobench's order: the position, the heading, each other angle, then each velocity
  // component on its own (a model whose velocities form a vector overrides this).
  virtual std::vector<std::vector<int>> distance_groups() const;
  virtual std::span<const std::string> state_names() const = 0;
  virtual std::span<const std::string> control_names() const = 0;
  virtual std::span<const std::string> control_units() const = 0;  // one per control, e.g. "m/s"
  virtual std::span<const LimitSpec> limit_specs() const = 0;

  // The value of a limit after overrides.
  virtual double limit(std::string_view name) const = 0;

  virtual ModelCapabilities capabilities() const = 0;
  // An exact steering function between two states (OMPL's steer()), or nullptr: planners
  // then bridge with the generic shooting solver (search/bridge_solver.hpp).
  virtual const SteeringFunction* steering() const { return nullptr; }

  // The model's control period (s): one step() lasts this long. Ours are 0.1 s (kDt);
  // Dynobench's planar quadrotor steps at 0.01 s.
  virtual double dt() const { return kDt; }

  virtual State step(const State& s, const Control& u) const = 0;
  // n steps under one control, exactly what step() gives n times over. A model may override it
  // to do the control's own work once (the car's tan of its steering angle): shooting bridges
  // roll many steps a segment.
  virtual State steps(const State& s, const Control& u, int n) const {
    State x = s;
    for (int k = 0; k < n; ++k) x = step(x, u);
    return x;
  }

  // Inverts step() by Newton's method from the guess s1 - dt f(s1, u). Returns nullopt when
  // it does not converge to tol (e.g. where a saturation switches inside the step).
  std::optional<StepBackResult> step_back(const State& s1, const Control& u,
                                          double tol = 1e-12) const;

  // One step back in time, steered: returns (s0, u) with step(s0, u) == s1 to ~1e-15, u
  // within bounds, s0 within limits. `command` is a point of the control set. For models whose
  // control is a velocity command tracked through a first-order lag (unicycle, quadrotor),
  // holding the command while integrating backwards diverges (the lag is stable forwards, so
  // unstable backwards); those models instead move the earlier state's velocity toward
  // `command` at a rate that keeps every RK4 stage out of saturation, and solve the control
  // that produces the later velocity in closed form. The default holds u = command and uses
  // step_back(). Returns nullopt when no admissible step exists.
  struct ReverseStep {
    State state;
    Control control;
  };
  virtual std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const;

  // The control BOW applies at state s for the candidate z in [0,1]^m, in forward or reverse
  // time (`backward`: the control handed to reverse_step). The default holds
  // control_from_unit(z): for velocity-commanded models that already means "drive at this
  // velocity". Models whose controls are rates override it with a tracking law, so that a
  // candidate means a target rather than a ramp into the limits.
  virtual Control window_control(const State& s, const Control& z, bool backward) const {
    (void)s;
    (void)backward;
    return control_from_unit(z);
  }

  // The candidate z in [0,1]^m that heads straight for `target` as fast as the model goes
  // (`backward`: the window runs back in time, so its earlier states approach the target),
  // or nullopt when the model offers none. A guided BOW window tries it first: in open space
  // it is the answer, found by one rollout instead of a Bayesian optimisation.
  virtual std::optional<Control> aim_unit(const State& s, const Vec3& target, bool backward) const {
    (void)s;
    (void)target;
    (void)backward;
    return std::nullopt;
  }

  // The slowest time constant (s) by which the velocities follow their commands through a
  // first-order lag; 0 for models whose controls are rates (the bicycle). Bridge solving
  // sizes its horizons by it (bridge_solver.cpp).
  virtual double velocity_lag_s() const { return 0.0; }

  // The admissible control that best holds s's velocities steady (a seed for bridge solving).
  virtual Control hold_control(const State& s) const = 0;

  // Control bounds: a box, plus any coupling the box cannot express (the quadrotor's
  // horizontal speed disc) checked by control_within_bounds.
  virtual Control control_lower() const = 0;
  virtual Control control_upper() const = 0;
  virtual bool control_within_bounds(const Control& u, double tol = 1e-9) const;
  // Maps z in [0,1]^m onto the admissible control set (BOW samples in the unit cube).
  virtual Control control_from_unit(const Control& z) const;
  // Inverse of control_from_unit.
  virtual Control unit_from_control(const Control& u) const;
  // A random point of [0,1]^m for BOW's initial candidates (as OMPL's control spaces allocate
  // their own control samplers). The default is uniform over the cube; a model whose useful
  // controls are rare under that draw says so by overriding it.
  virtual Control sample_unit(Rng& rng) const;

  // A box holding every admissible value of each velocity/steering component (the entries
  // of velocity_indices(); pose entries are left 0). Samplers of other planners (OMPL) need
  // it; state_limit_violation stays the exact test (the quadrotor's speed is a disc).
  virtual std::pair<State, State> velocity_box() const = 0;

  // The velocity/steering components within the limits of MODELS.md, to tol. Returns the
  // name of the first violated limit, or empty.
  virtual std::string state_limit_violation(const State& s, double tol = 1e-9) const = 0;

  // The state at rest at a pose: [x, y, theta] in 2-D, [x, y, z, yaw] for the quadrotor.
  State rest_state(std::span<const double> pose) const;
  int pose_dim() const { return position_dim() + 1; }

  Vec3 position(const State& s) const {
    return position_dim() == 3 ? Vec3(s[0], s[1], s[2]) : Vec3(s[0], s[1], 0.0);
  }
  double heading(const State& s) const { return s[heading_index()]; }
};

}  // namespace bowc
