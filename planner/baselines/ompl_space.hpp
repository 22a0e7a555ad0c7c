#pragma once
// Our problem in OMPL's terms, so that OMPL's control planners are measured on exactly the
// robot and world BOWConnect sees:
//   state space    R^n in our state layout (the replayed trajectory is ours, not OMPL's);
//                  the metric wraps the heading;
//   control space  the model's control bounds; the sampler draws through
//                  control_from_unit, so the quadrotor's speed disc is respected;
//   propagator     the model's RK4 step, one 0.1 s step at a time, with the swept check of
//                  each step folded in (OMPL control planners check only states);
//   validity       state limits plus the robot's clearance;
//   goal           the problem's goal disc/ball on the position.
// Every random stream is seeded from the request's seed.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>

#include "baselines/ompl_params.hpp"
#include "core/problem.hpp"

namespace bowc {

struct OmplCounters {
  std::atomic<std::uint64_t> propagation_steps{0};
  std::atomic<std::uint64_t> validity_checks{0};
};

struct OmplProblem {
  ompl::control::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<OmplCounters> counters;
};

OmplProblem make_ompl_problem(const Problem& problem, const OmplParams& params, std::uint64_t seed);

// The per-step controls of an OMPL control path (each control repeated for its duration).
std::vector<Control> per_step_controls(const ompl::control::PathControl& path, const MotionModel& model);

}  // namespace bowc
