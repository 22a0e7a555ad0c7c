// The car's approach cost (search/car_approach.hpp): distance plus a turning penalty, so
// that a window which turns a car toward its target counts as progress before the car gets
// any nearer (the rule that decides when a car's node retires, search/bowconnect.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/model_registry.hpp"
#include "search/car_approach.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

State car(double x, double y, double heading) {
  State s = State::Zero(5);
  s << x, y, heading, 0.5, 0.0;
  return s;
}

TEST(CarApproach, FacingThePointCostsItsDistance) {
  const Vec3 target(3.0, 4.0, 0.0);
  const double toward = std::atan2(4.0, 3.0);
  EXPECT_NEAR(car_approach_cost(car(0, 0, toward), 2, Vec3::Zero(), target, 5.0, 0.8, false), 5.0, 1e-12);
  // Backward trees' nodes move in reverse time: facing away is facing the point.
  EXPECT_NEAR(car_approach_cost(car(0, 0, toward + std::numbers::pi), 2, Vec3::Zero(), target, 5.0, 0.8, true), 5.0, 1e-12);
  // Facing away costs half a turn, measured modulo 2 pi.
  EXPECT_NEAR(car_approach_cost(car(0, 0, toward + 3.0 * std::numbers::pi), 2, Vec3::Zero(), target, 5.0, 0.8, false),
              5.0 + 0.8 * std::numbers::pi, 1e-9);
}

TEST(CarApproach, TurningTowardTheTargetIsProgressBeforeGettingNearer) {
  // The case that retired turning nodes: a car facing away from its target drives half a
  // circle of the minimum radius to the right. It ends no nearer (farther, in fact), yet it
  // now faces the target, and the cost says it is closer to reaching it.
  const auto model = make_model("bicycle");
  const int h = model->heading_index();
  const double radius = model->limit("wheelbase") / std::tan(model->limit("delta_max"));
  const Vec3 target(0.0, -5.0, 0.0);
  const State start = car(0, 0, std::numbers::pi / 2);  // facing +y, the target is at -y
  // Centre (R, 0): the half circle ends at (2R, 0) facing -y.
  const State half = car(2.0 * radius, 0.0, -std::numbers::pi / 2);
  const Vec3 p0(start[0], start[1], 0.0), p1(half[0], half[1], 0.0);
  EXPECT_GT((p1 - target).norm(), (p0 - target).norm());  // by distance: no progress
  EXPECT_LT(car_approach_cost(half, h, p1, target, (p1 - target).norm(), radius, false),
            car_approach_cost(start, h, p0, target, (p0 - target).norm(), radius, false));
}

TEST(CarApproach, NeverLessThanTheDistanceAndPlainDistanceWithoutTurnWeight) {
  Rng rng(11);
  for (int t = 0; t < 1000; ++t) {
    const State s = car(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-10, 10));
    const Vec3 p(s[0], s[1], 0.0), q(rng.uniform(-5, 5), rng.uniform(-5, 5), 0.0);
    const double d = (q - p).norm();
    const bool back = t % 2 == 1;
    EXPECT_GE(car_approach_cost(s, 2, p, q, d, rng.uniform(0.0, 2.0), back), d - 1e-12);
    EXPECT_LE(car_approach_cost(s, 2, p, q, d, 1.0, back), d + std::numbers::pi + 1e-12);
    EXPECT_DOUBLE_EQ(car_approach_cost(s, 2, p, q, d, 0.0, back), d);
  }
}

}  // namespace
}  // namespace bowc
