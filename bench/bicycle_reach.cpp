// Is there any way out? Breadth-first search over the bicycle from a problem's start
// (docs/MEASUREMENTS.md, "Intel with the bicycle: a way out exists"). Built with the
// benchmarks (so that it keeps compiling) as build/bench/bowc_bicycle_reach:
//   ./bowc_bicycle_reach held PROBLEM.json MARGIN HOLD EXIT_X EXIT_Y
//       controls a in {-a_max, 0, a_max}, delta_rate in {-max, 0, max}, each held HOLD steps
//   ./bowc_bicycle_reach window PROBLEM.json MARGIN GRID COMMIT REQUIRED EXIT_X EXIT_Y
//       BOW's windows: a setpoint z on a GRID x GRID lattice of [0,1]^2 (window_control each
//       step), feasible when its first REQUIRED steps are free; children after 5, 10, COMMIT steps
// Both stop at the first state with x > EXIT_X and y < EXIT_Y, and print the chain.
// Intel: ./bowc_bicycle_reach held paper-intel.json 0.002 3 -15.5 17.2
//        ./bowc_bicycle_reach window paper-intel.json 0.002 6 17 27 -15.5 17.2  (map path made absolute)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <unordered_map>
#include <vector>

#include "io/problem.hpp"
#include "world/world.hpp"
using namespace bowc;

int main(int argc, char** argv) {
  const bool window = argc > 1 && std::strcmp(argv[1], "window") == 0;
  if (argc < (window ? 9 : 7)) return 2;
  ProblemOptions po;
  po.model = "bicycle";
  auto loaded = load_problems(argv[2], po);
  Problem& p = loaded.problems.front();
  const MotionModel& m = *p.model;
  const double rad = p.robot_radius + std::atof(argv[3]);
  const int grid = window ? std::atoi(argv[4]) : 3, hold = window ? 0 : std::atoi(argv[4]);
  const int commit = window ? std::atoi(argv[5]) : hold, req = window ? std::atoi(argv[6]) : hold;
  const double ex = std::atof(argv[window ? 7 : 5]), ey = std::atof(argv[window ? 8 : 6]);
  struct Node {
    State s;
    long parent;
    Control z;
    int len;
  };
  std::vector<Node> nodes{{p.start_state(), -1, Control::Zero(2), 0}};
  // States binned at 8 cm, 5 degrees, 0.125 m/s and 0.14 rad of steering.
  auto key = [](const State& s) {
    const long long kx = std::lround(s[0] / 0.08), ky = std::lround(s[1] / 0.08);
    double th = std::fmod(s[2], 2 * M_PI);
    if (th < 0) th += 2 * M_PI;
    const long long kt = std::lround(th / (2 * M_PI) * 72) % 72, kv = std::lround(s[3] / 0.125), kd = std::lround(s[4] / 0.14);
    return (((kx * 4096 + ky) * 128 + kt) * 16 + kv) * 16 + kd + 8;
  };
  std::unordered_map<long long, long> seen{{key(nodes[0].s), 0}};
  std::deque<long> queue{0};
  long found = -1;
  std::vector<State> traj(static_cast<std::size_t>(req) + 1);
  const double amax = m.limit("a_max"), rmax = m.limit("delta_rate_max");
  while (!queue.empty() && found < 0) {
    const long i = queue.front();
    queue.pop_front();
    for (int a = 0; a < grid && found < 0; ++a)
      for (int b = 0; b < grid && found < 0; ++b) {
        Control z(2);
        z << a / double(grid - 1), b / double(grid - 1);
        traj[0] = nodes[static_cast<std::size_t>(i)].s;
        bool ok = true;
        for (int k = 0; k < req && ok; ++k) {
          const Control u = window ? m.window_control(traj[k], z, false)
                                   : Control((Control(2) << (2 * z[0] - 1) * amax, (2 * z[1] - 1) * rmax).finished());
          traj[k + 1] = m.step(traj[k], u);
          ok = p.world->motion_free(m.position(traj[k]), m.position(traj[k + 1]), rad);
        }
        if (!ok) continue;
        for (int c : window ? std::vector<int>{5, 10, commit} : std::vector<int>{hold}) {
          const State& s = traj[static_cast<std::size_t>(c)];
          const auto k = key(s);
          if (seen.count(k)) continue;
          seen[k] = static_cast<long>(nodes.size());
          nodes.push_back({s, i, z, c});
          queue.push_back(static_cast<long>(nodes.size()) - 1);
          if (s[0] > ex && s[1] < ey) {
            found = static_cast<long>(nodes.size()) - 1;
            break;
          }
        }
      }
  }
  std::printf("explored %zu states, %s\n", nodes.size(), found >= 0 ? "REACHED" : "not reached");
  std::vector<long> chain;
  for (long i = found; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Node& n = nodes[static_cast<std::size_t>(*it)];
    std::printf("%.2f %.2f heading %.0f v %.2f delta %.2f | z %.2f %.2f, %d steps\n", n.s[0], n.s[1],
                std::fmod(n.s[2] * 180 / M_PI + 720, 360), n.s[3], n.s[4], n.z[0], n.z[1], n.len);
  }
  return found >= 0 ? 0 : 1;
}
