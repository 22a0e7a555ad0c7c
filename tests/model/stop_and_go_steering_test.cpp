// The bicycle's steering function (model/stop_and_go_steering.hpp): Dubins paths end where they
// should, and the bridge joins pairs at speed and steering that the shooting solver cannot,
// as the model's own integration of in-bounds controls, ending on the target in every
// component (v and delta included).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "model/model_registry.hpp"
#include "search/bridge_solver.hpp"
#include "model/stop_and_go_steering.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

// The steering function of a bicycle with these options (the model's own uses the defaults).
StopAndGoSteering steering_of(const MotionModel& m, StopAndGoOptions o = {}) {
  return StopAndGoSteering(m, {m.limit("wheelbase"), m.limit("a_max"), m.limit("delta_max"), m.limit("delta_rate_max"),
                               m.limit("v_max")}, o);
}

TEST(Dubins, ShortestPathsEndAtTheGoalPose) {
  Rng rng(3);
  for (int t = 0; t < 500; ++t) {
    const Vec3 a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-4, 4));
    const Vec3 b(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-4, 4));
    const double r = rng.uniform(0.3, 2.0);
    const auto p = dubins_shortest(a, b, r);
    ASSERT_TRUE(p.has_value()) << t;  // a forward Dubins path always exists
    const Vec3 e = dubins_end(a, *p, r);
    EXPECT_NEAR(e[0], b[0], 1e-6);
    EXPECT_NEAR(e[1], b[1], 1e-6);
    EXPECT_NEAR(std::remainder(e[2] - b[2], 2 * std::numbers::pi), 0.0, 1e-6);
    EXPECT_GE(p->total, (b.head<2>() - a.head<2>()).norm() - 1e-9);  // never shorter than the chord
  }
}

TEST(Dubins, KnownLengths) {
  // Straight ahead: the distance. A U-turn to the left, 2R across: half a circle.
  auto s = dubins_shortest(Vec3(0, 0, 0), Vec3(3, 0, 0), 1.0);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->total, 3.0, 1e-9);
  auto u = dubins_shortest(Vec3(0, 0, 0), Vec3(0, 2, std::numbers::pi), 1.0);
  ASSERT_TRUE(u);
  EXPECT_NEAR(u->total, std::numbers::pi, 1e-9);
  // Straight behind: no shorter than a loop (turn around and come back).
  auto back = dubins_shortest(Vec3(0, 0, 0), Vec3(-1, 0, 0), 1.0);
  ASSERT_TRUE(back);
  EXPECT_GT(back->total, 2 * std::numbers::pi);
}

// Random bicycle states at speed with the wheels turned, 0.3-2 m apart with any headings:
// what two trees' neighbouring nodes look like.
struct Pair {
  State f, b;
};
std::vector<Pair> random_pairs(const MotionModel& m, Rng& rng, int n) {
  std::vector<Pair> out;
  const double dmax = m.limit("delta_max");
  for (int t = 0; t < n; ++t) {
    State f = m.rest_state(std::vector<double>{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-3, 3)});
    State b = f;
    const double ang = rng.uniform(-3.1, 3.1), d = rng.uniform(0.3, 2.0);
    b[0] += d * std::cos(ang);
    b[1] += d * std::sin(ang);
    b[2] = rng.uniform(-3.1, 3.1);
    f[3] = rng.uniform(0.0, 1.0);
    b[3] = rng.uniform(0.0, 1.0);
    f[4] = rng.uniform(-dmax, dmax);
    b[4] = rng.uniform(-dmax, dmax);
    out.push_back({f, b});
  }
  return out;
}

void expect_exact_bridge(const MotionModel& m, const State& f, const State& b, const Bridge& br) {
  ASSERT_EQ(br.states.size(), br.controls.size() + 1);
  State s = f;
  for (std::size_t k = 0; k < br.controls.size(); ++k) {
    ASSERT_TRUE(m.control_within_bounds(br.controls[k], 0.0)) << k;
    s = m.step(s, br.controls[k]);
    ASSERT_EQ((s - br.states[k + 1]).cwiseAbs().maxCoeff(), 0.0) << k;
    ASSERT_EQ(m.state_limit_violation(s, 1e-12), "") << k;
  }
  EXPECT_LE(state_distance(m, s, b), 1e-7);  // every component, v and delta included
  EXPECT_LE(std::abs(s[3] - b[3]), 1e-7);
  EXPECT_LE(std::abs(s[4] - b[4]), 1e-7);
}

TEST(StopAndGoSteering, JoinsPairsAtSpeedInEveryComponent) {
  for (double wheelbase : {0.5, 0.69, 1.0}) {
    auto m = make_model("bicycle", {{"wheelbase", wheelbase}});
    ASSERT_NE(m->steering(), nullptr);
    Rng rng(11);
    StopAndGoOptions o;
    o.max_path = 12.0;  // loops included: a 1 m wheelbase turns on a 1.3 m radius
    const StopAndGoSteering st = steering_of(*m, o);
    int scored = 0, solved = 0;
    for (const auto& pr : random_pairs(*m, rng, 300)) {
      const double score = st.score(pr.f, pr.b);
      BridgeCounters c;
      const auto br = st.steer(pr.f, pr.b, c);
      if (score >= 0) ++scored;
      if (!br) continue;
      ++solved;
      expect_exact_bridge(*m, pr.f, pr.b, *br);
    }
    std::printf("[ car bridge ] wheelbase %.2f: %d scored <= max_path, %d solved of 300\n", wheelbase, scored, solved);
    ASSERT_GT(scored, 50);
    // The score estimates the same path: what it admits, the bridge joins (up to the few
    // pairs whose exact path just exceeds max_path).
    EXPECT_GE(solved, scored * 95 / 100);
  }
}

// The reason for the steering function: the generic shooting solver joins (almost) none of
// the pairs above, because pose, speed and steering must all match within ~1-4 s.
TEST(StopAndGoSteering, TheShootingSolverCannotJoinTheseBicyclePairs) {
  auto m = make_model("bicycle");
  Rng rng(11);
  int shooting = 0, car = 0;
  const auto pairs = random_pairs(*m, rng, 60);
  for (const auto& pr : pairs) {
    BridgeCounters c;
    shooting += solve_bridge_auto(*m, pr.f, pr.b, BridgeOptions{}, c).has_value();
    car += m->steering()->steer(pr.f, pr.b, c).has_value();
  }
  std::printf("[ car bridge ] shooting %d, stop-and-go %d of %zu\n", shooting, car, pairs.size());
  EXPECT_LE(shooting, 6);
  EXPECT_GE(car, 3 * shooting + 10);
}

TEST(StopAndGoSteering, RefusesPathsLongerThanItsLimitAndOtherModels) {
  auto m = make_model("bicycle");
  State f = m->rest_state(std::vector<double>{0, 0, 0});
  State b = m->rest_state(std::vector<double>{-1, 0, 0});  // behind: needs a loop of > 2 pi R
  StopAndGoOptions o;
  o.max_path = 3.0;
  BridgeCounters c;
  EXPECT_FALSE(steering_of(*m, o).steer(f, b, c).has_value());
  EXPECT_LT(steering_of(*m, o).score(f, b), 0.0);
  o.max_path = 12.0;
  const auto br = steering_of(*m, o).steer(f, b, c);
  ASSERT_TRUE(br.has_value());
  expect_exact_bridge(*m, f, b, *br);
  // Models that turn in place declare no exact steering: they bridge by shooting.
  EXPECT_EQ(make_model("unicycle")->steering(), nullptr);
  EXPECT_EQ(make_model("quadrotor")->steering(), nullptr);
}

}  // namespace
}  // namespace bowc
