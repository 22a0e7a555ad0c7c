// GP update and query at N = 10 and 30 (what BOW's windows see), 48 (their capacity) and
// 100 (a larger capacity, to show the O(N^2) growth).
#include <random>

#include <benchmark/benchmark.h>

#include "gp/gaussian_process.hpp"

namespace {

bowc::Control random_point(std::mt19937_64& rng, int dim) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  bowc::Control x(dim);
  for (int d = 0; d < dim; ++d) x[d] = u(rng);
  return x;
}

// The capacity BOW uses when it holds N, else the larger one.
template <class F>
void with_gp(int n, F&& f) {
  if (n <= bowc::GaussianProcess::kCapacity) f(bowc::GaussianProcess(bowc::SeArdKernel::isotropic(2, 0.3), 1e-6));
  else f(bowc::BasicGaussianProcess<128>(bowc::SeArdKernel::isotropic(2, 0.3), 1e-6));
}

void BM_GpUpdate(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  std::mt19937_64 rng(1);
  std::vector<bowc::Control> xs;
  for (int i = 0; i < n; ++i) xs.push_back(random_point(rng, 2));
  with_gp(n, [&](auto gp) {
    for (auto _ : st) {
      gp.clear();
      for (const auto& x : xs) gp.add(x, x[0]);
      benchmark::DoNotOptimize(gp.size());
    }
  });
  st.SetItemsProcessed(st.iterations() * n);  // per rank-one update, averaged over 1..N
}

void BM_GpQuery(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  std::mt19937_64 rng(2);
  with_gp(n, [&](auto gp) {
    for (int i = 0; i < n; ++i) {
      auto x = random_point(rng, 2);
      gp.add(x, x[1]);
    }
    std::vector<bowc::Control> qs;
    for (int i = 0; i < 256; ++i) qs.push_back(random_point(rng, 2));
    std::size_t i = 0;
    for (auto _ : st) {
      auto p = gp.predict(qs[i++ & 255]);
      benchmark::DoNotOptimize(p);
    }
  });
  st.SetItemsProcessed(st.iterations());
}

BENCHMARK(BM_GpUpdate)->Arg(10)->Arg(30)->Arg(48)->Arg(100);
BENCHMARK(BM_GpQuery)->Arg(10)->Arg(30)->Arg(48)->Arg(100);

}  // namespace
