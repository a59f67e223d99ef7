// Throughput of MaterialModel::update_n on the seed aluminium, in points per
// second, for a plastic path (every point yields: radial return with Newton)
// and an elastic path (small increments: trial stress accepted).
#include "cs/mat/material_library.hpp"
#include "cs/mat/material_model.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace cs::mat;

void run_update_n(benchmark::State& bstate, double strain_increment) {
  const MaterialModel model(find_material("aluminium-seed"));
  const std::size_t n = static_cast<std::size_t>(bstate.range(0));
  std::vector<PointIncrement> inc(n);
  std::vector<PointState> st(n, model.initial_state(300.0));
  std::vector<PointResponse> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = static_cast<double>(i % 97) / 97.0;
    inc[i].dt = 1e-10;
    inc[i].rho = 2710.0 * (1.0 + 1e-3 * phase);
    inc[i].dD << strain_increment, 0.3 * strain_increment * phase, 0,
        0.3 * strain_increment * phase, -0.5 * strain_increment, 0, 0, 0, 0;
    inc[i].dW << 0, 1e-5 * phase, 0, -1e-5 * phase, 0, 0, 0, 0, 0;
  }
  for (auto _ : bstate) {
    model.update_n(n, inc.data(), st.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (strain_increment < 1e-6)  // keep the elastic path elastic
      for (auto& s : st) s.s.setZero();
  }
  bstate.SetItemsProcessed(static_cast<int64_t>(bstate.iterations()) * static_cast<int64_t>(n));
  bstate.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(bstate.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate);
}

// 1e-3 per step: far beyond yield (σY/3G ≈ 1.8e-3 total), so every step is plastic.
void BM_update_n_plastic(benchmark::State& s) { run_update_n(s, 1e-3); }
// 1e-8 per step with the stress reset each sweep: always below yield.
void BM_update_n_elastic(benchmark::State& s) { run_update_n(s, 1e-8); }

}  // namespace

BENCHMARK(BM_update_n_plastic)->Arg(4096)->Arg(65536);
BENCHMARK(BM_update_n_elastic)->Arg(4096)->Arg(65536);
BENCHMARK_MAIN();
