#pragma once
// Our own feasibility checker: the rules of docs/MODELS.md "What feasible means", in C++.
// Planners run it on every trajectory before returning it, and the tests run it on every
// trajectory they see; ../shared/tools/verify_traj.py is the independent second opinion.
//
// It is at least as strict as the Python checker: the replay tolerance is tighter, and the
// sweep uses World::motion_free, which is conservative with respect to the exact geometry
// (the checker samples the swept disc every 1 cm; we bound it continuously).
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "core/trajectory.hpp"

namespace bowc {

struct FeasibilityReport {
  bool ok = false;
  std::vector<std::string> reasons;
  double max_replay_error = 0.0;
};

struct FeasibilityOptions {
  double replay_tol = 1e-9;   // ours replays bit-for-bit; the Python checker allows 1e-5
  double limit_tol = 1e-9;
  bool check_solved = true;
};

FeasibilityReport check_feasibility(const Problem& problem, const Trajectory& t,
                                    const FeasibilityOptions& options = {});

}  // namespace bowc
