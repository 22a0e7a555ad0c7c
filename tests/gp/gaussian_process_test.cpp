// The GP against closed forms and a batch solve; the incremental factor must not drift.
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "gp/gaussian_process.hpp"

namespace bowc {
namespace {

Control c1(double a) { return Control::Constant(1, a); }

TEST(GaussianProcess, OneSampleClosedForm) {
  // One sample (x0, y0): mean(x) = m + k(x,x0) (y0 - m) / (s2 + n); with m = y0 the mean is y0
  // everywhere, and var(x) = s2 - k(x,x0)^2 / (s2 + n).
  const double l = 0.5, s2 = 2.0, noise = 1e-4;
  GaussianProcess gp(SeArdKernel::isotropic(1, l, s2), noise);
  ASSERT_TRUE(gp.add(c1(0.2), -3.0));
  for (double x : {0.0, 0.2, 0.45, 1.0}) {
    const double k = s2 * std::exp(-0.5 * (x - 0.2) * (x - 0.2) / (l * l));
    const auto p = gp.predict(c1(x));
    EXPECT_NEAR(p.mean, -3.0, 1e-12);
    EXPECT_NEAR(p.variance, s2 - k * k / (s2 + noise), 1e-12) << x;
  }
}

TEST(GaussianProcess, TwoSamplesClosedForm) {
  // Two samples: with m = (y0 + y1)/2, weights alpha = K^-1 (y - m) by the 2x2 inverse.
  const double l = 0.3, s2 = 1.0, noise = 1e-6;
  GaussianProcess gp(SeArdKernel::isotropic(1, l, s2), noise);
  ASSERT_TRUE(gp.add(c1(0.1), 1.0));
  ASSERT_TRUE(gp.add(c1(0.5), 3.0));
  const double k01 = std::exp(-0.5 * 0.16 / (l * l));
  const double a = s2 + noise, det = a * a - k01 * k01;
  const double m = 2.0, r0 = -1.0, r1 = 1.0;
  const double al0 = (a * r0 - k01 * r1) / det, al1 = (-k01 * r0 + a * r1) / det;
  for (double x : {0.0, 0.3, 0.7}) {
    const double k0 = std::exp(-0.5 * (x - 0.1) * (x - 0.1) / (l * l));
    const double k1 = std::exp(-0.5 * (x - 0.5) * (x - 0.5) / (l * l));
    const double mean = m + k0 * al0 + k1 * al1;
    const double var = s2 - (k0 * (a * k0 - k01 * k1) + k1 * (-k01 * k0 + a * k1)) / det;
    const auto p = gp.predict(c1(x));
    EXPECT_NEAR(p.mean, mean, 1e-10) << x;
    EXPECT_NEAR(p.variance, var, 1e-10) << x;
  }
}

TEST(GaussianProcess, IncrementalFactorMatchesABatchSolve) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int dim = 4, n = 40;
  SeArdKernel kern;
  kern.inv_length_sq = Control(dim);
  kern.inv_length_sq << 1 / 0.09, 1 / 0.25, 1 / 0.16, 1.0;
  kern.signal_variance = 1.3;
  const double noise = 1e-6;
  GaussianProcess gp(kern, noise);
  std::vector<Control> xs;
  std::vector<double> ys;
  for (int i = 0; i < n; ++i) {
    Control x(dim);
    for (int d = 0; d < dim; ++d) x[d] = u(rng);
    const double y = std::sin(3 * x[0]) + x[1] * x[2] - x[3];
    if (gp.add(x, y)) {
      xs.push_back(x);
      ys.push_back(y);
    }
  }
  ASSERT_GE(gp.size(), 35);
  const int m = static_cast<int>(xs.size());
  Eigen::MatrixXd K(m, m);
  Eigen::VectorXd Y(m);
  for (int i = 0; i < m; ++i) {
    Y[i] = ys[static_cast<std::size_t>(i)];
    for (int j = 0; j < m; ++j) K(i, j) = kern(xs[static_cast<std::size_t>(i)], xs[static_cast<std::size_t>(j)]) + (i == j ? noise : 0.0);
  }
  const double mean = Y.mean();
  Eigen::LLT<Eigen::MatrixXd> llt(K);
  const Eigen::VectorXd alpha = llt.solve((Y.array() - mean).matrix());
  for (int t = 0; t < 50; ++t) {
    Control x(dim);
    for (int d = 0; d < dim; ++d) x[d] = u(rng);
    Eigen::VectorXd k(m);
    for (int i = 0; i < m; ++i) k[i] = kern(xs[static_cast<std::size_t>(i)], x);
    const double mu = mean + k.dot(alpha);
    const double var = kern(x, x) - k.dot(llt.solve(k));
    const auto p = gp.predict(x);
    EXPECT_NEAR(p.mean, mu, 1e-6);
    EXPECT_NEAR(p.variance, var, 1e-6);
    EXPECT_NEAR(gp.predict_mean(x), mu, 1e-6);
  }
  // At a sample the posterior interpolates (noise is tiny).
  EXPECT_NEAR(gp.predict(xs[3]).mean, ys[3], 1e-3);
}

// Two GPs over the same inputs (BOW's reward and constraint GPs) predicted together: the same
// means and variances as two separate predictions, to rounding.
TEST(GaussianProcess, SharedInputPredictionsEqualSeparateOnes) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SeArdKernel kern = SeArdKernel::isotropic(3, 0.35);
  GaussianProcess a(kern, 1e-6), b(kern, 1e-6);
  for (int i = 0; i < 12; ++i) {
    Control x(3);
    for (int d = 0; d < 3; ++d) x[d] = u(rng);
    ASSERT_EQ(a.add(x, std::cos(4 * x[0]) - x[2]), b.add(x, x[1] > 0.5 ? 1.0 : -0.4));
    for (int t = 0; t < 20; ++t) {
      Control q(3);
      for (int d = 0; d < 3; ++d) q[d] = u(rng);
      const auto [pa, pb] = a.predict_shared(b, q);
      const auto sa = a.predict(q), sb = b.predict(q);
      EXPECT_NEAR(pa.mean, sa.mean, 1e-12);
      EXPECT_NEAR(pb.mean, sb.mean, 1e-12);
      EXPECT_NEAR(pa.variance, sa.variance, 1e-12);
      EXPECT_NEAR(pb.variance, sb.variance, 1e-12);
    }
  }
  GaussianProcess empty(kern, 1e-6);
  const auto [pe, pa] = empty.predict_shared(a, Control::Constant(3, 0.5));  // sizes differ
  EXPECT_DOUBLE_EQ(pe.variance, 1.0);
  EXPECT_DOUBLE_EQ(pa.mean, a.predict(Control::Constant(3, 0.5)).mean);
}

TEST(GaussianProcess, RefusesDuplicatesAndOverflow) {
  GaussianProcess gp(SeArdKernel::isotropic(1, 0.5), 0.0);
  ASSERT_TRUE(gp.add(c1(0.5), 1.0));
  EXPECT_FALSE(gp.add(c1(0.5), 2.0));  // would make K singular without noise
  GaussianProcess g2(SeArdKernel::isotropic(1, 0.01), 1e-8);
  for (int i = 0; i < GaussianProcess::kCapacity; ++i) ASSERT_TRUE(g2.add(c1(i * 0.02), 0.0));
  EXPECT_FALSE(g2.add(c1(5.0), 0.0));
  EXPECT_EQ(g2.size(), GaussianProcess::kCapacity);
}

}  // namespace
}  // namespace bowc
