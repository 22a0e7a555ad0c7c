#include "gp/acquisition.hpp"

#include <cmath>
#include <numbers>

namespace bowc {

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double expected_improvement(const GpPrediction& reward, double best) {
  const double s = reward.sigma();
  const double d = reward.mean - best;
  if (s < 1e-12) return std::max(d, 0.0);
  const double z = d / s;
  return d * normal_cdf(z) + s * normal_pdf(z);
}

double probability_feasible(const GpPrediction& c) {
  const double s = c.sigma();
  if (s < 1e-12) return c.mean >= 0.0 ? 1.0 : 0.0;
  return normal_cdf(c.mean / s);
}

double paper_acquisition(const GpPrediction& reward, const GpPrediction& constraint, double kappa) {
  return (reward.mean - kappa * reward.sigma()) * probability_feasible(constraint);
}

}  // namespace bowc
