#include "gp/gaussian_process.hpp"

#include <cmath>

namespace bowc {

SeArdKernel SeArdKernel::isotropic(int dim, double length_scale, double signal_variance) {
  SeArdKernel k;
  k.inv_length_sq = Control::Constant(dim, 1.0 / (length_scale * length_scale));
  k.signal_variance = signal_variance;
  return k;
}

template <int C>
BasicGaussianProcess<C>::BasicGaussianProcess(SeArdKernel kernel, double noise_variance)
    : kernel_(std::move(kernel)), noise_(noise_variance) {
  clear();
}

template <int C>
void BasicGaussianProcess<C>::clear() {
  n_ = 0;
  prior_mean_ = 0.0;
  // Storage stays at capacity; only the leading n x n block is ever read.
  y_.resize(kCapacity);
  alpha_.resize(kCapacity);
  chol_.resize(kCapacity, kCapacity);
}

template <int C>
bool BasicGaussianProcess<C>::add(const Control& x, double y) {
  if (n_ >= kCapacity) return false;
  // New row of the Cholesky factor: solve L l = k(X, x); diagonal sqrt(k(x,x) + noise - l.l).
  Vector k(n_);
  for (int i = 0; i < n_; ++i) k[i] = kernel_(xs_[i], x);
  Vector l = k;
  if (n_ > 0) chol_.topLeftCorner(n_, n_).template triangularView<Eigen::Lower>().solveInPlace(l);
  const double d2 = kernel_(x, x) + noise_ - (n_ > 0 ? l.squaredNorm() : 0.0);
  if (!(d2 > 1e-12 * kernel_.signal_variance)) return false;
  chol_.row(n_).head(n_) = l.transpose();
  chol_(n_, n_) = std::sqrt(d2);
  xs_[n_] = x;
  y_[n_] = y;
  ++n_;
  prior_mean_ = y_.head(n_).mean();
  refresh_weights();
  return true;
}

template <int C>
void BasicGaussianProcess<C>::refresh_weights() {
  auto a = alpha_.head(n_);
  a = y_.head(n_).array() - prior_mean_;
  const auto L = chol_.topLeftCorner(n_, n_).template triangularView<Eigen::Lower>();
  L.solveInPlace(a);
  L.transpose().solveInPlace(a);
}

template <int C>
double BasicGaussianProcess<C>::predict_mean(const Control& x) const {
  double m = prior_mean_;
  for (int i = 0; i < n_; ++i) m += kernel_(xs_[i], x) * alpha_[i];
  return m;
}

template <int C>
double BasicGaussianProcess<C>::solved_squared_norm(double* k) const {
  double s = 0.0;
  for (int j = 0; j < n_; ++j) {
    const double* col = chol_.data() + static_cast<std::ptrdiff_t>(j) * chol_.outerStride();
    const double v = k[j] / col[j];
    k[j] = v;
    s += v * v;
    for (int i = j + 1; i < n_; ++i) k[i] -= col[i] * v;
  }
  return s;
}

template <int C>
GpPrediction BasicGaussianProcess<C>::predict(const Control& x) const {
  if (n_ == 0) return {prior_mean_, kernel_(x, x)};
  double k[kCapacity];
  double mean = prior_mean_;
  for (int i = 0; i < n_; ++i) {
    k[i] = kernel_(xs_[i], x);
    mean += k[i] * alpha_[i];
  }
  return {mean, kernel_(x, x) - solved_squared_norm(k)};
}

template <int C>
std::pair<GpPrediction, GpPrediction> BasicGaussianProcess<C>::predict_shared(const BasicGaussianProcess& other,
                                                                              const Control& x) const {
  if (other.n_ != n_ || n_ == 0) return {predict(x), other.predict(x)};
  double k[kCapacity];
  double m = prior_mean_, mo = other.prior_mean_;
  for (int i = 0; i < n_; ++i) {
    k[i] = kernel_(xs_[i], x);
    m += k[i] * alpha_[i];
    mo += k[i] * other.alpha_[i];
  }
  const double var = kernel_(x, x) - solved_squared_norm(k);
  return {{m, var}, {mo, var}};
}

template class BasicGaussianProcess<48>;
template class BasicGaussianProcess<128>;

}  // namespace bowc
