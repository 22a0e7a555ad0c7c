#pragma once
// Turning tree paths into answers: forward controls, an optional bridge and the backward
// branch's controls become one control sequence, which is replayed from the exact start
// (the replay *is* the trajectory), cut where it first enters the goal region, and checked.
#include <optional>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "core/trajectory.hpp"

namespace bowc {

// nullopt (with `why` set) when the replay misses the goal or fails any check.
std::optional<Trajectory> assemble_solution(const Problem& problem, std::vector<Control> controls,
                                            std::string* why = nullptr);

// With a goal that is a whole state and a model that steers exactly: t shortened by steered
// jumps (from each third state to the farthest later one, or the goal state, that the steering
// reaches sooner, in sight and free of obstacles), replayed from the start and checked again;
// nullopt when nothing is shorter. A tree's path winds; the steered jumps are straight.
std::optional<Trajectory> shorten_by_steering(const Problem& problem, const Trajectory& t);

}  // namespace bowc
