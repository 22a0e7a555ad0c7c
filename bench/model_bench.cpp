// One RK4 step per model, and one inverted step (the backward trees' inner loop); the
// shortest Dubins path between random poses (every car bridge's score and first guess).
#include <benchmark/benchmark.h>

#include <vector>

#include "model/dubins.hpp"
#include "model/model_registry.hpp"
#include "util/rng.hpp"

namespace {

void BM_Step(benchmark::State& st, const char* name) {
  auto m = bowc::make_model(name);
  std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
  bowc::State s = m->rest_state(pose);
  bowc::Control z = bowc::Control::Constant(m->control_dim(), 0.7);
  const bowc::Control u = m->control_from_unit(z);
  for (auto _ : st) {
    s = m->step(s, u);
    benchmark::DoNotOptimize(s);
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_StepBack(benchmark::State& st, const char* name) {
  auto m = bowc::make_model(name);
  std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
  bowc::State s = m->rest_state(pose);
  const bowc::Control u = m->control_from_unit(bowc::Control::Constant(m->control_dim(), 0.6));
  for (int k = 0; k < 30; ++k) s = m->step(s, u);
  for (auto _ : st) {
    auto r = m->step_back(s, u);
    benchmark::DoNotOptimize(r);
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_DubinsShortest(benchmark::State& st) {
  bowc::Rng rng(3);
  std::vector<bowc::Vec3> poses;
  for (int i = 0; i < 256; ++i) poses.emplace_back(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-4, 4));
  std::size_t i = 0;
  for (auto _ : st) {
    auto p = bowc::dubins_shortest(poses[i % 256], poses[(i * 7 + 1) % 256], 0.5);
    benchmark::DoNotOptimize(p);
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}

BENCHMARK(BM_DubinsShortest);
BENCHMARK_CAPTURE(BM_Step, unicycle, "unicycle");
BENCHMARK_CAPTURE(BM_Step, bicycle, "bicycle");
BENCHMARK_CAPTURE(BM_Step, quadrotor, "quadrotor");
BENCHMARK_CAPTURE(BM_StepBack, unicycle, "unicycle");
BENCHMARK_CAPTURE(BM_StepBack, bicycle, "bicycle");
BENCHMARK_CAPTURE(BM_StepBack, quadrotor, "quadrotor");

}  // namespace
