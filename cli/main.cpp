// bowconnect: the command-line face of the planner library.
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "util/input_error.hpp"

namespace {

const char* kUsage = R"(usage: bowconnect COMMAND [ARGS]

commands:
  check PROBLEM.json        validate a problem or a problem set; print a JSON summary
                            [--model M] plan with model M instead of the problem's
  render PROBLEM.json|MAP --out FILE.png
                            draw the map, start, goal and robot (its disc, or a car's rectangles; 3-D: top view)
                            [--trajectory T.json] overlay a trajectory, coloured by speed
                            [--model M] [--size PIXELS]

  plan PROBLEM.json         plan; write the trajectory JSON (stdout, or --out T.json;
                            --out T.yaml: Dynobench's states and actions)
                            PROBLEM may be a Dynobench problem (envs/SYSTEM/P.yaml)
                            [--planner bowconnect|bow|rrt|sst|est|kpiece|pdst]
                            [--model M] [--seed N]
                            [--time-limit S] [--workers K] [--deterministic]
                            [--param NAME=VALUE]... planner parameters (see README)

  verify PROBLEM TRAJECTORY judge a trajectory (ours as JSON, or Dynobench's YAML)
                            [--rules ours|dynobench] ours: exact replay, swept
                            footprint; dynobench: their tolerances, states only

  problems MAP|PROBLEM.json --random N
                            random valid problems on a map (a problem lends its robot):
                            start and goal free with room to spare, the goal reachable
                            and at least --min-path away (default min(8 m, 40% of the
                            diagonal)), the start facing along its way; a problem set
                            [--seed S] [--model M] [--robot-radius R] [--goal-radius R]
                            [--min-path M] [--time-limit S (10)] [--out FILE]

  bench --problem P.json... --planner NAME... --out DIR
                            run every (problem, model, planner, seed) as an isolated
                            process; DIR/runs.jsonl grows as runs finish, and a
                            rerun resumes; then table.md, speedup.md, summary.json,
                            planner-arena/*.log, time.png, length.png in DIR
                            [--model M...] [--trials N (5)] [--time-limit S]
                            [--jobs J (1)] [--param NAME=VALUE]... [--verifier CMD]
        --list              print the runs as JSON job lines instead (for a cluster)
        --run JOB|-         execute one job line alone (with --out: record it in DIR)
        --report            only rebuild DIR's reports from DIR/runs.jsonl

exit codes: 0 success, 1 ran but did not succeed, 2 bad input (message on stderr)
)";

}  // namespace

// A command plans right after loading its map. Memory the loading freed stays in the heap (no
// trimming, no separate mappings for large blocks, one arena for every thread) so that the plan
// reuses pages already touched: a first touch costs about 10 us on the virtual machines we
// measure on, a fifth of a short plan's time (docs/MEASUREMENTS.md, "Where BOWConnect's
// milliseconds went").
void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
  mallopt(M_ARENA_MAX, 1);
}

int main(int argc, char** argv) {
  keep_freed_memory();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "check") return bowc::cli::check_command(args);
    if (cmd == "render") return bowc::cli::render_command(args);
    if (cmd == "plan") return bowc::cli::plan_command(args);
    if (cmd == "bench") return bowc::cli::bench_command(args);
    if (cmd == "problems") return bowc::cli::problems_command(args);
    if (cmd == "verify") return bowc::cli::verify_command(args);
    std::cerr << "bowconnect: unknown command '" << cmd << "': expected check, render, plan, verify, problems or bench\n";
    return 2;
  } catch (const bowc::InputError& e) {
    std::cerr << "bowconnect " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const bowc::cli::UsageError& e) {
    std::cerr << "bowconnect " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bowconnect " << cmd << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
