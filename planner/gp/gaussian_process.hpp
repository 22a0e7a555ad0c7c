#pragma once
// A Gaussian process regressor for BOW's small, growing sample sets, after limbo: the
// Cholesky factor of the kernel matrix is extended by one row per sample (O(N^2)), never
// refactorised, and queries cost O(N) for the mean and O(N^2) for the variance.
//
// Storage is fixed-capacity (Capacity samples of up to kMaxControlDim inputs), inline in
// the object: adding a sample or querying never touches the heap. BOW's windows need 48;
// 128 exists for the benchmarks that show how the costs grow (N = 100).
#include <utility>

#include <Eigen/Core>

#include "util/types.hpp"

namespace bowc {

// Squared-exponential ARD kernel k(a, b) = s2 * exp(-0.5 * sum_i ((a_i - b_i) / l_i)^2).
struct SeArdKernel {
  Control inv_length_sq;  // 1 / l_i^2 per input dimension
  double signal_variance = 1.0;

  static SeArdKernel isotropic(int dim, double length_scale, double signal_variance = 1.0);
  double operator()(const Control& a, const Control& b) const {
    return signal_variance * std::exp(-0.5 * ((a - b).cwiseAbs2().cwiseProduct(inv_length_sq)).sum());
  }
};

struct GpPrediction {
  double mean;
  double variance;
  double sigma() const { return std::sqrt(std::max(variance, 0.0)); }
};

template <int Capacity>
class BasicGaussianProcess {
 public:
  static constexpr int kCapacity = Capacity;

  BasicGaussianProcess(SeArdKernel kernel, double noise_variance);

  // Forget every sample; the kernel stays.
  void clear();
  // Adds (x, y). Returns false (and adds nothing) when full or when x duplicates a sample so
  // closely that the factor would lose positive definiteness beyond the noise.
  bool add(const Control& x, double y);
  GpPrediction predict(const Control& x) const;
  double predict_mean(const Control& x) const;
  // Predictions of this GP and of `other` at x, for two GPs that hold the same inputs, added
  // in the same order, with the same kernel and noise (BOW's reward and constraint GPs): their
  // Cholesky factors are then identical, so one kernel vector and one triangular solve serve
  // both, half the cost of two predict() calls. Falls back to two calls when the sizes differ.
  std::pair<GpPrediction, GpPrediction> predict_shared(const BasicGaussianProcess& other, const Control& x) const;

  int size() const { return n_; }
  double prior_mean() const { return prior_mean_; }
  const SeArdKernel& kernel() const { return kernel_; }

 private:
  void refresh_weights();  // alpha = K^-1 (y - m), O(N^2) by two triangular solves
  // |L^-1 k|^2 by forward substitution, column by column (contiguous in the column-major
  // factor). Written out because Eigen's general triangular solver costs more than the
  // arithmetic at these sizes (N <= 48): it was 12% of a quad-4 plan under perf.
  double solved_squared_norm(double* k) const;

  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kCapacity, kCapacity>;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kCapacity, 1>;

  SeArdKernel kernel_;
  double noise_;
  int n_ = 0;
  double prior_mean_ = 0.0;  // the constant prior mean: the mean of the samples so far
  Control xs_[kCapacity];
  Vector y_;
  Matrix chol_;  // lower-triangular L with L L^T = K + noise I
  Vector alpha_;
};

// Instantiated in gaussian_process.cpp for these capacities only.
extern template class BasicGaussianProcess<48>;
extern template class BasicGaussianProcess<128>;
using GaussianProcess = BasicGaussianProcess<48>;

}  // namespace bowc
