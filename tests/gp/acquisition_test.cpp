// The sign test: when the best reward lies behind an obstacle, the constrained acquisition
// must choose the feasible region, and the paper's printed formula does not.
#include <gtest/gtest.h>

#include "gp/acquisition.hpp"

namespace bowc {
namespace {

TEST(Acquisition, ExpectedImprovementClosedForm) {
  // EI at mean = best, sigma = 1 is phi(0) = 0.39894...
  EXPECT_NEAR(expected_improvement({0.0, 1.0}, 0.0), 0.3989422804014327, 1e-12);
  EXPECT_NEAR(expected_improvement({2.0, 0.0}, 0.5), 1.5, 1e-12);
  EXPECT_NEAR(probability_feasible({0.0, 4.0}), 0.5, 1e-12);
  EXPECT_NEAR(normal_cdf(1.0), 0.8413447460685429, 1e-12);
}

// A 1-D control u in [0, 1]; an obstacle covers u > 0.6 (constraint c(u) = 0.6 - u), and the
// reward -(distance to target) is best at u = 0.9, behind it.
TEST(Acquisition, ConstrainedAcquisitionChoosesTheFeasibleRegion) {
  GaussianProcess reward(SeArdKernel::isotropic(1, 0.2), 1e-8);
  GaussianProcess constraint(SeArdKernel::isotropic(1, 0.2), 1e-8);
  ConstrainedEi acq;
  auto r = [](double u) { return -std::abs(u - 0.9) * 5.0; };
  auto c = [](double u) { return 0.6 - u; };
  for (double u : {0.05, 0.3, 0.5, 0.65, 0.8, 0.95}) {
    reward.add(Control::Constant(1, u), r(u));
    constraint.add(Control::Constant(1, u), c(u));
    if (c(u) >= 0 && (!acq.has_feasible || r(u) > acq.best_feasible_reward)) {
      acq.best_feasible_reward = r(u);
      acq.has_feasible = true;
    }
  }
  double best_ours = -1, best_ours_u = -1, best_paper = -1e18, best_paper_u = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double u = i / 1000.0;
    const Control x = Control::Constant(1, u);
    const auto pr = reward.predict(x), pc = constraint.predict(x);
    if (const double a = acq(pr, pc); a > best_ours) best_ours = a, best_ours_u = u;
    if (const double a = paper_acquisition(pr, pc, 1.0); a > best_paper) best_paper = a, best_paper_u = u;
  }
  EXPECT_LT(best_ours_u, 0.6) << "constrained EI chose an infeasible control";
  EXPECT_GT(best_ours_u, 0.45) << "constrained EI should push toward the target, up to the obstacle";
  EXPECT_GT(best_paper_u, 0.6) << "the paper's formula is expected to fail this test (it prefers collisions)";
}

TEST(Acquisition, WithoutAFeasibleSampleItSeeksFeasibility) {
  ConstrainedEi acq;  // no incumbent
  EXPECT_GT(acq({-5.0, 0.1}, {1.0, 0.1}), acq({-0.1, 0.1}, {-1.0, 0.1}));
}

}  // namespace
}  // namespace bowc
