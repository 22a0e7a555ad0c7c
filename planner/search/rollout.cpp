#include "search/rollout.hpp"

#include <algorithm>
#include <limits>

namespace bowc {

namespace {

// Steps out.states[k0] on to at most `steps` (roll_out's loop); prev_margin is that state's
// clearance beyond the radius.
void advance(const Problem& problem, Direction dir, const Control& z, int k0, int steps, int required, double radius,
             const Vec3& target, Rollout& out, RolloutCounters& counters, const CostToGo* field, double prev_margin) {
  const MotionModel& m = *problem.model;
  const World& w = *problem.world;
  steps = std::min(steps, static_cast<int>(out.controls.size()));
  Vec3 prev = m.position(out.states[static_cast<std::size_t>(k0)]);
  // A footprint's first test (the disc holding it swept along the step) is answered by the
  // clearance already read at the step's start where that exceeds the disc and the step.
  const double bounding = problem.footprint ? problem.footprint->bounding_radius() : 0.0;
  for (int k = k0; k < steps; ++k) {
    if (dir == Direction::Forward) {
      out.controls[k] = m.window_control(out.states[k], z, false);
      out.states[k + 1] = m.step(out.states[k], out.controls[k]);
    } else {
      auto r = m.reverse_step(out.states[k], m.window_control(out.states[k], z, true));
      if (!r) break;  // no admissible earlier state: the window simply ends here
      out.states[k + 1] = r->state;
      out.controls[k] = r->control;
    }
    ++counters.steps;
    const Vec3 p = m.position(out.states[k + 1]);
    const double margin = w.clearance(p) - radius;
    ++counters.collision_checks;
    // The clearance at the previous state bounds the whole segment when it exceeds its
    // length (1-Lipschitz); only otherwise is the swept check needed.
    // A footprint of rectangles (Dynobench's robots) is checked as such; the disc's margin
    // (around the position, of the inscribed radius) still feeds the constraint GP.
    const bool free = problem.footprint
                          ? prev_margin + radius - bounding >= (p - prev).norm() + World::kContactMargin ||
                                problem.footprint->motion_free(w, out.states[k], out.states[k + 1])
                          : margin >= 0.0 && (prev_margin >= (p - prev).norm() || w.motion_free(prev, p, radius));
    const bool within = k < required;
    if (within) out.min_margin = std::min(out.min_margin, margin);
    if (!free) {
      if (within) {
        out.collided = true;
        out.min_margin = std::min(out.min_margin, -0.01);
      }
      break;
    }
    out.steps = k + 1;
    const double d = field ? field->at(p) : (p - target).norm();
    if (d < out.cut_distance) {
      out.cut_distance = d;
      out.cut = k + 1;
    }
    prev = p;
    prev_margin = margin;
  }
}

}  // namespace

void roll_out(const Problem& problem, Direction dir, const State& from, const Control& z, int steps,
              int required, double radius, const Vec3& target, Rollout& out, RolloutCounters& counters,
              const CostToGo* field) {
  ++counters.rollouts;
  out.steps = 0;
  out.collided = false;
  out.states[0] = from;
  out.min_margin = problem.world->clearance(problem.model->position(from)) - radius;
  // The cut is the closest state *after* the origin: a window whose every state recedes
  // still has a best state (the one that turns back soonest), rather than none.
  out.cut = 0;
  out.cut_distance = std::numeric_limits<double>::infinity();
  advance(problem, dir, z, 0, steps, required, radius, target, out, counters, field, out.min_margin);
}

void extend_roll_out(const Problem& problem, Direction dir, const Control& z, int steps, int required, double radius,
                     const Vec3& target, Rollout& out, RolloutCounters& counters, const CostToGo* field) {
  if (out.collided) return;
  const double margin = problem.world->clearance(problem.model->position(out.states[static_cast<std::size_t>(out.steps)])) - radius;
  advance(problem, dir, z, out.steps, steps, required, radius, target, out, counters, field, margin);
}

}  // namespace bowc
