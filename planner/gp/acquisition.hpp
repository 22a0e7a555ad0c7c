#pragma once
// Constrained acquisition for BOW: expected improvement of the reward, weighted by the
// probability that the constraint (the window's minimum clearance margin) is >= 0.
//
// Why not the paper's alpha = (mu_r - kappa sigma_r) * P_feas: rewards are negative
// distances, so a smaller P_feas makes that product *larger* (closer to zero) and it
// prefers controls that collide. EI is non-negative, so multiplying by P_feas can only
// demote a candidate for being likely infeasible. Until a feasible sample exists there is
// no incumbent to improve on, and the acquisition is P_feas alone (find feasibility first).
#include "gp/gaussian_process.hpp"

namespace bowc {

double normal_pdf(double z);
double normal_cdf(double z);

// E[max(f - best, 0)] for f ~ N(mean, variance): maximisation.
double expected_improvement(const GpPrediction& reward, double best);
// P(c >= 0) for c ~ N(mean, variance).
double probability_feasible(const GpPrediction& constraint);

struct ConstrainedEi {
  double best_feasible_reward = 0.0;
  bool has_feasible = false;
  double operator()(const GpPrediction& reward, const GpPrediction& constraint) const {
    const double pf = probability_feasible(constraint);
    return has_feasible ? expected_improvement(reward, best_feasible_reward) * pf : pf;
  }
};

// The paper's printed formula, kept only so that a test can show why it is not used.
double paper_acquisition(const GpPrediction& reward, const GpPrediction& constraint, double kappa);

}  // namespace bowc
