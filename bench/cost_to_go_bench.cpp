// What a planner's cost-to-go field costs to build (world/cost_to_go.hpp): the forward trees'
// field (to the goal, as far as the start needs) of every problem in maps/problems.json and,
// when present, the paper's problem set, as a plan builds it. Not cached: each iteration
// builds the field anew, as the first plan on a map does.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "io/problem.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

void field_of(benchmark::State& state, const Problem& p) {
  const Vec3 start = p.model->position(p.start_state());
  for (auto _ : state) {
    CostToGo field(*p.world, p.goal, p.goal_radius, p.robot_radius, &start);
    benchmark::DoNotOptimize(field.passable_cells());
  }
}

// One benchmark per problem (with the first model its map fits), named by its set and name.
const int registered = [] {
  const fs::path sets[] = {fs::path(BOWC_SOURCE_DIR) / "maps" / "problems.json",
                           fs::path(BOWC_SOURCE_DIR).parent_path() / "shared" / "paper-maps" / "problems.json"};
  for (const fs::path& set : sets) {
    if (!fs::exists(set)) continue;
    static std::vector<LoadedProblems> keep;
    keep.push_back(load_problems(set, ProblemOptions{}));
    std::string last;
    for (const Problem& p : keep.back().problems) {
      if (p.name == last) continue;  // the same problem with another model: the same field
      last = p.name;
      const std::string name = "BM_CostToGo/" + set.parent_path().filename().string() + "/" + p.name;
      benchmark::RegisterBenchmark(name.c_str(), [&p](benchmark::State& s) { field_of(s, p); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return 0;
}();

}  // namespace
}  // namespace bowc
