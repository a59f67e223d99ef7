// One SPH step on the seed case (25 µm Al on Al, 780 m/s, plane strain) at
// resolution N (particles across the diameter; the substrate is 7 D × 7 D, so
// N = 40 gives about 80 k particles). The solver is first advanced into the
// impact (10 ns) so that contact, plasticity and artificial viscosity all
// work. items_per_second = particle-steps per second; threads from
// OMP_NUM_THREADS.  Run: OMP_NUM_THREADS=2 bench_sph_step
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/solver.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>
#include <memory>

namespace {

std::unique_ptr<cs::sph::Solver> seed_solver(int resolution) {
  const auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                                     "benchmarks/cases/al_on_al_seed.toml");
  const auto o = cs::sph::parse_sph_options(c);
  auto setup = cs::sph::build_impact(c, o, 780.0, resolution, false);
  auto s = std::make_unique<cs::sph::Solver>(std::move(setup.system), o, setup.contact,
                                             setup.domain);
  while (s->time() < 10e-9)
    if (!s->step()) break;
  return s;
}

void BM_SphStepSeedCase(benchmark::State& state) {
  auto solver = seed_solver(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    if (!solver->step()) {
      state.SkipWithError(solver->failure().c_str());
      break;
    }
  }
  const auto n = static_cast<double>(solver->system().size());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(solver->system().size()));
  state.counters["particles"] = n;
  state.counters["threads"] = omp_get_max_threads();
  state.counters["neighbours"] = solver->mean_neighbors();
}

}  // namespace

BENCHMARK(BM_SphStepSeedCase)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
