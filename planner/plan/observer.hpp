#pragma once
// Observation hooks for the server's streams and the studio. Planners call them only through
// a non-null pointer, and build the costly payloads (windows, GP grids) only for the windows
// an observer takes, so an unobserved plan pays nothing and a watched one little. Hooks are
// called on the worker threads: an observer copies what it keeps and returns at once
// (serialising belongs on its own thread).
#include <vector>

#include "plan/direction.hpp"
#include "util/types.hpp"

namespace bowc {

struct EdgeEvent {
  int worker = 0;
  Direction direction = Direction::Forward;
  int parent_node = -1;           // the node the new chain hangs from
  Vec3 parent_position = Vec3::Zero();  // where that node is
  std::vector<Vec3> positions;    // the new chain's positions, from the parent outward
};

struct WindowCandidateEvent {
  Control z;                      // the point in [0,1]^m the GP saw
  Control control;                // the control it applies first (window_control at the origin)
  double reward;                  // progress (normalised) toward the local target
  double margin;                  // the window's minimum clearance margin (m)
  bool feasible;
  bool from_acquisition;          // chosen by the acquisition (false: initial random sample)
  bool aimed = false;             // the model's control aimed along the field (aim_first), not random
  std::vector<Vec3> rollout;      // positions of the rollout, as a polyline
};

// GP predictions on a grid over two chosen control dimensions (the others at the chosen
// control's values), row-major, grid_size x grid_size, over [0,1]^2.
struct WindowGrid {
  int dim_x = 0, dim_y = 1;
  int size = 0;
  std::vector<float> reward_mean, reward_sigma, p_feasible, acquisition;
};

struct WindowEvent {
  int worker;
  Direction direction;
  Vec3 from;
  Vec3 target;
  std::vector<WindowCandidateEvent> candidates;
  int chosen = -1;                // index into candidates, -1 when none was feasible
  WindowGrid grid;
};

struct ConnectionEvent {
  int worker;                     // the worker that tried it (the thread calling on_connection)
  int forward_worker, backward_worker;
  Vec3 forward_position, backward_position;
  bool accepted;
  double bridge_error;            // max-norm state error at the bridge's end
  std::vector<Vec3> bridge;       // bridge positions when one was solved
};

class PlanObserver {
 public:
  virtual ~PlanObserver() = default;
  virtual void on_edges(const EdgeEvent&) {}
  // Return true to receive WindowEvent::grid filled in (costly: grid_size^2 GP queries).
  virtual bool wants_window_grid() const { return false; }
  virtual int window_grid_size() const { return 24; }
  virtual bool wants_windows() const { return false; }
  // Asked by `worker` as each window starts, when wants_windows(): whether on_window will be
  // called for this one. A watcher that can show some 30 windows a second samples here, so
  // the windows it would not send are never built.
  virtual bool take_window(int /*worker*/) { return true; }
  virtual void on_window(const WindowEvent&) {}
  virtual void on_connection(const ConnectionEvent&) {}
  virtual void on_solution(const std::vector<Vec3>& /*positions*/) {}
};

}  // namespace bowc
