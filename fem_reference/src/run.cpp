// cs::fem::run(): one impact of a deck with the FEM reference, from the
// problem set-up to the result record. The time loop, the end rule, the
// outcome, the metrics and the series are the outcome layer's
// (cs/impact/impact_run.hpp), the same as for SPH; this file builds the
// solver and wraps it in an ImpactProbe.
//
// Outputs of a run directory: summary.json (the record), series.h5/.csv,
// rezone.json with [fem.experimental] rezone (what the rezones did, RezoneSummary),
// frames.h5 + points.xdmf (the live nodes as material points, the layout the
// SPH particles use) and the element frames frame_NNNN.h5 + frames.xdmf of
// deal.II's DataOut for ParaView.
#include "cs/fem/run.hpp"

#include "cs/fem/explicit_solver.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/io/text_output.hpp"
#include "fem_probe.hpp"

#include <nlohmann/json.hpp>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <exception>

namespace cs::fem {

io::ResultRecord run(const deck::Case& c, const io::RunRequest& request) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (request.threads > 0) omp_set_num_threads(request.threads);
  io::ResultRecord rec = impact::start_record("fem", c, request);
  io::TimeSeries series = impact::make_impact_series(c.geometry);
  try {
    const Problem problem = make_problem(c, request);
    ExplicitSolver solver(problem);
    rec.n_points = static_cast<long long>(solver.n_elements());
    FemProbe probe(solver, problem, request.out_dir, c.output.frames);

    const impact::RunSetup setup = impact::run_setup("fem", c, request);  // body 0 = particle
    const double e0 = probe.energy().in_model;
    impact::run_impact(probe, setup, rec, series);
    if (problem.options.erosion)
      std::fprintf(stderr, "fem: %.0f m/s: eroded %s\n", rec.velocity_m_s,
                   solver.erosion_summary(e0).c_str());
    if (problem.options.rezone) {
      const RezoneSummary z = solver.rezone_summary();
      if (!request.out_dir.empty()) {  // beside summary.json: the record has no rezone fields
        const nlohmann::json j{{"passes", z.passes},
                               {"node_moves", z.node_moves},
                               {"max_move_m", z.max_move},
                               {"kinetic_change_of_E0", z.kinetic_change / e0},
                               {"internal_change_of_E0", z.internal_change / e0},
                               {"shear_elastic_change_of_E0", z.shear_elastic_change / e0}};
        io::write_text_atomically(request.out_dir / "rezone.json", j.dump(2) + "\n");
      }
      std::fprintf(stderr,
                   "fem: %.0f m/s: rezoned %lld times, %lld node moves (largest %.3g um), "
                   "kinetic energy %+.3g %% of E0, internal %+.2g %% of E0 (elastic shear %+.3g %%)\n",
                   rec.velocity_m_s, z.passes, z.node_moves, 1e6 * z.max_move,
                   100.0 * z.kinetic_change / e0, 100.0 * z.internal_change / e0,
                   100.0 * z.shear_elastic_change / e0);
    }
    if (problem.options.remesh) {
      const RemeshSummary m = solver.remesh_summary();
      if (!request.out_dir.empty()) {  // beside summary.json: the record has no remesh fields
        const nlohmann::json j{{"remeshes", {{"particle", m.remeshes[0]}, {"substrate", m.remeshes[1]}}},
                               {"elements_after", {{"particle", m.elements[0]}, {"substrate", m.elements[1]}}},
                               {"remap_of_E0", m.remap / e0},
                               {"kinetic_restored_of_E0", m.kinetic_restored / e0},
                               {"max_mass_rescale", m.max_mass_rescale},
                               {"max_mass_error", m.max_mass_error},
                               {"limited_points", m.limited_points},
                               {"nodes_outside", m.nodes_outside},
                               {"wall_s", m.wall_seconds}};
        io::write_text_atomically(request.out_dir / "remesh.json", j.dump(2) + "\n");
      }
      std::fprintf(stderr,
                   "fem: %.0f m/s: remeshed the particle %lld times, the substrate %lld times; remap %+.3g %% "
                   "of E0, kinetic energy restored %.3g %% of E0; %.1f s of remeshing\n",
                   rec.velocity_m_s, m.remeshes[0], m.remeshes[1], 100.0 * m.remap / e0,
                   100.0 * m.kinetic_restored / e0, m.wall_seconds);
    }
  } catch (const std::exception& ex) {
    rec.status = std::string("failed: ") + ex.what();
  }
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!request.out_dir.empty()) impact::write_impact_outputs(rec, series, request.out_dir);
  return rec;
}

}  // namespace cs::fem
