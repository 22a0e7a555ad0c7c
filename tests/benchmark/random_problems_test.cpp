// Random problems (benchmark/random_problems.hpp): every one passes the problem checks (the
// robot fits at start and goal), its goal is reachable and far enough along the field, its
// start faces along its way, and a seed reproduces its problems exactly.
#include <gtest/gtest.h>

#include <fstream>

#include "benchmark/random_problems.hpp"
#include "io/problem.hpp"
#include "support/test_paths.hpp"
#include "util/input_error.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

TEST(RandomProblems, ValidReachableAndReproducible) {
  for (const std::string name : {"bugtrap", "office", "quad-2"}) {
    RandomProblemOptions o;
    o.count = 8;
    o.seed = 5;
    const auto file = test::maps_dir() / (name + ".problem.json");
    const nlohmann::json set = random_problems(file, o);
    ASSERT_EQ(set["problems"].size(), 8u);
    EXPECT_EQ(random_problems(file, o), set) << "the same seed must give the same problems";
    o.seed = 6;
    EXPECT_NE(random_problems(file, o)["problems"], set["problems"]);
    // Written out, the set loads as any problem set does: every problem with every model.
    const auto dir = test::temp_dir("random");
    std::ofstream(dir / "set.json") << set.dump();
    const LoadedProblems loaded = load_problems(dir / "set.json", {});
    ASSERT_GE(loaded.problems.size(), 8u);
    const double min_path = set["generated"]["min_path_m"];
    for (const Problem& p : loaded.problems) {
      const CostToGo field(*p.world, p.goal, p.goal_radius, p.robot_radius, nullptr, true);
      const Vec3 start = p.model->position(p.start_state());
      EXPECT_GE(field.at(start), min_path - 1e-6) << p.name;
      EXPECT_GE(p.start_clearance, 0.0);
      // Facing along the way: the field's way ahead lies within 90 degrees of the heading.
      const Vec3 ahead = field.ahead(start, 1.0) - start;
      const double h = p.start.back();
      EXPECT_GT(ahead[0] * std::cos(h) + ahead[1] * std::sin(h), 0.0) << p.name;
    }
  }
}

TEST(RandomProblems, RefusesWhatCannotBeMet) {
  RandomProblemOptions o;
  o.count = 3;
  o.min_path_m = 500.0;  // longer than any path on the map
  EXPECT_THROW(random_problems(test::maps_dir() / "forest.problem.json", o), InputError);
  o.min_path_m.reset();
  o.count = 0;
  EXPECT_THROW(random_problems(test::maps_dir() / "forest.problem.json", o), InputError);
}

}  // namespace
}  // namespace bowc
