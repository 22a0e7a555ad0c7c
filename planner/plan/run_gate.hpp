#pragma once
// Pausing and stepping a run, for teaching. A planner that supports it calls
// before_window(worker) ahead of every BOW window; the call blocks while the run is paused
// and returns at once otherwise (or when the run is cancelled). Time spent blocked is not
// planning time: the planner adds paused_seconds() to its budget.
namespace bowc {

class RunGate {
 public:
  virtual ~RunGate() = default;
  virtual void before_window(int worker) = 0;
  virtual double paused_seconds() const = 0;
};

}  // namespace bowc
