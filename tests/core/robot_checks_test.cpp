// steer_free (core/robot_checks.hpp): the first free bridge of a steering's alternatives, a
// slower kind where the faster one's preview sweeps a wall, and, given a limit, no Newton
// solve where the preview ends far off its target.
#include <gtest/gtest.h>

#include "core/robot_checks.hpp"
#include "io/dynobench_problem.hpp"
#include "support/test_paths.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

std::optional<DynobenchProblem> parking(const char* system) {
  const auto root = test::dynobench_dir();
  if (!root) return std::nullopt;
  return read_dynobench_problem(*root / "envs" / system / "parallelpark_0.yaml");
}

// Random poses above the parked cars of unicycle1_v0's parking; where the fastest alternative's
// preview is blocked and a slower one's bridge is free, that one is what steer_free returns.
TEST(SteerFree, FallsBackToASlowerBridgeThatIsFree) {
  const auto d = parking("unicycle1_v0");
  if (!d) GTEST_SKIP() << "../shared/dynobench is absent";
  const Problem& p = d->problem;
  const SteeringFunction& steering = *p.model->steering();
  Rng rng(5);
  int fell_back = 0, free = 0;
  for (int t = 0; t < 400; ++t) {
    State a(3), b(3);
    a << rng.uniform(0.3, 2.7), rng.uniform(0.3, 1.0), rng.uniform(-3, 3);
    b << rng.uniform(0.3, 2.7), rng.uniform(0.3, 1.0), rng.uniform(-3, 3);
    if (!p.footprint->state_free(*p.world, a) || !p.footprint->state_free(*p.world, b)) continue;
    BridgeCounters c;
    const SteeredBridge got = steer_free(p, steering, a, b, p.robot_radius, c);
    if (!got.free) continue;
    ++free;
    EXPECT_TRUE(robot_path_free(p, got.free->states, p.robot_radius)) << t;
    const auto options = steering.alternatives(a, b, std::numeric_limits<double>::infinity());
    ASSERT_FALSE(options.empty());
    const std::vector<State> first = options.front()->preview(a, b);
    if (!first.empty() && !robot_path_free(p, first, p.robot_radius)) {
      ++fell_back;
      EXPECT_GT(c.preview_rejections, 0) << t;
    }
  }
  EXPECT_GT(free, 50);
  EXPECT_GT(fell_back, 0);
}

// The car with a trailer: given a limit, a preview ending farther off its target (the
// trailer's angle, which the Dubins first guess ignores) is turned down before Newton is run.
TEST(SteerFree, APreviewEndingFarOffIsNotSolved) {
  const auto d = parking("car1_v0");
  if (!d) GTEST_SKIP() << "../shared/dynobench is absent";
  const Problem& p = d->problem;
  const SteeringFunction& steering = *p.model->steering();
  Rng rng(8);
  int far = 0, near = 0;
  for (int t = 0; t < 300; ++t) {
    State a(4), b(4);
    a << rng.uniform(0.5, 3.0), rng.uniform(1.2, 2.0), rng.uniform(-0.5, 0.5), 0.0;
    a[3] = a[2] + rng.uniform(-0.8, 0.8);
    b << a[0] + rng.uniform(0.5, 1.5), a[1] + rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 0.5), 0.0;
    b[3] = b[2] + rng.uniform(-0.8, 0.8);
    const std::vector<State> preview = steering.preview(a, b);
    if (preview.empty()) continue;
    BridgeCounters c;
    constexpr double kLimit = 1.0;
    const SteeredBridge got = steer_free(p, steering, a, b, p.robot_radius, c, {.max_preview_error = kLimit});
    if (state_distance(*p.model, preview.back(), b) > kLimit) {
      ++far;
      EXPECT_EQ(got.tried, 0) << t;
      EXPECT_EQ(c.attempts, 0) << t;
      EXPECT_EQ(c.preview_rejections, 1) << t;
    } else if (robot_path_free(p, preview, p.robot_radius)) {
      ++near;
      EXPECT_EQ(got.tried, 1) << t;
    }
  }
  EXPECT_GT(far, 0);
  EXPECT_GT(near, 0);
}

}  // namespace
}  // namespace bowc
