// One explicit step of the FEM reference solver on the seed case
// (benchmarks/cases/al_on_al_seed.toml, plane strain, 780 m/s) at several
// resolutions, reported as element-steps per second (the record's
// point_steps_per_s). The solver is first advanced to 1 ns so that the
// particle is in contact and the material points are plastic, as in a run;
// it is set up afresh (outside the timing) once it passes 2 ns, before the
// Lagrangian mesh distorts at the jet (≈ 4.8 ns at 20 elements across the
// diameter, ≈ 2.8 ns at 40).
#include "cs/deck/case_deck.hpp"
#include "cs/fem/explicit_solver.hpp"

#include <benchmark/benchmark.h>

#include <omp.h>

#include <memory>

namespace {

using namespace cs;

void BM_FemExplicitStep(benchmark::State& st) {
  const deck::Case c = deck::load_case(CS_BENCH_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  io::RunRequest req;
  req.velocity = 780.0;
  req.resolution = static_cast<int>(st.range(0));
  req.threads = static_cast<int>(st.range(1));
  const fem::Problem problem = fem::make_problem(c, req);
  auto fresh = [&] {
    auto s = std::make_unique<fem::ExplicitSolver>(problem);
    s->advance_to(1.0e-9);
    return s;
  };
  std::unique_ptr<fem::ExplicitSolver> s = fresh();
  const double n_elements = static_cast<double>(s->n_elements());
  for (auto _ : st) {
    if (s->time() > 2.0e-9) {
      st.PauseTiming();
      s = fresh();
      st.ResumeTiming();
    }
    if (!s->step()) {
      st.SkipWithError(s->failure().c_str());
      break;
    }
  }
  st.counters["elements"] = n_elements;
  st.counters["element_steps_per_s"] = benchmark::Counter(
      n_elements * static_cast<double>(st.iterations()),
      benchmark::Counter::kIsRate);
  omp_set_num_threads(omp_get_num_procs());
}

BENCHMARK(BM_FemExplicitStep)
    ->ArgNames({"resolution", "threads"})
    ->Args({20, 1})
    ->Args({20, 2})
    ->Args({40, 1})
    ->Args({40, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
