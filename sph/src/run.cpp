// cs::sph::run(): one impact of a deck with the SPH solver, from the set-up to
// the result record. The time loop, the end rule, the outcome, the metrics
// and the series are the outcome layer's (cs/impact/impact_run.hpp), the same
// as for the FEM reference; this file builds the solver and wraps it in an
// ImpactProbe.
#include "cs/sph/run.hpp"

#include "cs/impact/impact_run.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/sph_options.hpp"
#include "sph_probe.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace cs::sph {

namespace {

/// What check_deck refuses and estimates, given the deck's options as read.
impact::StepModel check_options(const deck::Case& c, const SphOptions& opt) {
  check_cohesion(c, c.cohesion.enabled);
  // Δt = cfl h / (c + v) with h = h_over_dx dx (integration.cpp); the
  // defaults (0.3, 1.3) give 0.39 dx / (c + v), above the estimate's 0.2.
  const SphOptions defaults;
  const double relative = opt.cfl * opt.h_over_dx / (defaults.cfl * defaults.h_over_dx);
  const char* key = opt.fixed_time_step > 0.0 ? "sph.fixed_time_step"
                    : relative < 1.0             ? (opt.cfl < defaults.cfl ? "sph.cfl" : "sph.h_over_dx")
                                                 : "";
  return {impact::kSphBytesPerPoint, impact::kCourantLowerBound * std::min(1.0, relative),
          opt.fixed_time_step, key};
}

}  // namespace

impact::StepModel check_deck(const deck::Case& c) { return check_options(c, parse_sph_options(c)); }

io::ResultRecord run(const deck::Case& c, const io::RunRequest& req) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (req.threads > 0) omp_set_num_threads(req.threads);
  io::ResultRecord rec = impact::start_record("sph", c, req);
  io::TimeSeries series = impact::make_impact_series(c.geometry);
  try {
    const SphOptions opt = parse_sph_options(c);  // once: [sph] is read strictly, and once is enough
    check_options(c, opt);
    ImpactSetup setup = build_impact(c, opt, rec.velocity_m_s, rec.resolution, rec.cohesion);
    std::vector<double> damping = std::move(setup.damping_rate);
    Solver solver(std::move(setup.system), opt, setup.contact, setup.domain);
    if (opt.absorbing.enabled()) solver.set_absorbing_layer(std::move(damping));
    rec.n_points = static_cast<long long>(solver.system().size());
    SphProbe probe(solver, setup.particle_body, req.out_dir, c.output.frames);

    impact::RunSetup run = impact::run_setup("sph", c, req);
    run.particle_body = setup.particle_body;
    run.substrate_body = setup.substrate_body;
    impact::run_impact(probe, run, rec, series);
    std::fprintf(stderr,
                 "sph: pair work per particle-step: %.2f Verlet-list entries, %.2f neighbours "
                 "inside the support\n",
                 solver.list_entries_per_particle_step(), solver.neighbors_per_particle_step());
  } catch (const std::exception& ex) {
    rec.status = std::string("failed: ") + ex.what();
  }
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!req.out_dir.empty()) impact::write_impact_outputs(rec, series, req.out_dir);
  return rec;
}

}  // namespace cs::sph
