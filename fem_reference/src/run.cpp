// cs::fem::run(): one impact of a deck, from the problem set-up to the result
// record (DESIGN.md, "The result record"), with the time series and frames.
//
// Outputs of a run directory: summary.json (the record), series.h5/.csv (the
// histories, with the SPH solver's column names where the quantity is the
// same: see the series below), frames.h5 (the nodes as points, the SPH layout
// that benchmarks/plots read; points.xdmf indexes it) and the element frames
// frame_NNNN.h5 + frames.xdmf of deal.II's DataOut for ParaView.
#include "cs/fem/run.hpp"

#include "cs/fem/explicit_solver.hpp"
#include "cs/io/point_frames.hpp"
#include "cs/io/time_series.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

namespace cs::fem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

io::ResultRecord run(const deck::Case& c, const io::RunRequest& request) {
  const auto wall0 = Clock::now();
  io::ResultRecord rec;
  rec.method = "fem";
  rec.case_name = c.name;
  rec.cohesion = request.cohesion;

  const Problem problem = make_problem(c, request);  // deck errors throw here
  rec.velocity_m_s = problem.impact_velocity;
  rec.resolution = problem.resolution;
  if (problem.threads > 0) omp_set_num_threads(problem.threads);
  rec.provenance = io::current_provenance(c.sha256);
  rec.provenance.threads = omp_get_max_threads();

  std::unique_ptr<ExplicitSolver> solver;
  try {
    solver = std::make_unique<ExplicitSolver>(problem);
  } catch (const std::exception& e) {
    rec.status = std::string("failed: mesh set-up: ") + e.what();
    rec.wall_s = seconds_since(wall0);
    if (!request.out_dir.empty()) {
      std::filesystem::create_directories(request.out_dir);
      io::write_run_summary(rec, request.out_dir);
    }
    return rec;
  }
  ExplicitSolver& s = *solver;
  const bool write = !request.out_dir.empty();
  if (write) std::filesystem::create_directories(request.out_dir);

  // Histories: the particle's centre-of-mass velocity, its kinetic energy and
  // the energy budget. The names up to "total_error_rel" and "contact_pairs",
  // "dt", "intact_bonds", "broken_bonds" are the SPH solver's (same quantity):
  //   internal   the stored elastic/EOS energy (internal − plastic − viscous heat)
  //   thermal    β × plastic work (Taylor–Quinney)
  //   total      the energy in the model now: kinetic + internal energy
  //              (heat included) + penalty springs + cohesive work
  //   total_error_rel  |total + eroded − E0 − external| / E0
  // FEM's own: eroded (energy carried out by eroded elements, a sink, like
  // SPH's "absorbed"), external (work of the held supports), eroded_elements,
  // eroded_mass and eroded_particle_mass [kg/m or kg].
  const bool per_depth = problem.geometry == deck::Geometry::plane_strain;
  const char* energy_units = per_depth ? "J/m" : "J";
  const char* mass_units = per_depth ? "kg/m" : "kg";
  io::TimeSeries series({"time", "particle_com_vx", "particle_com_vy", "particle_kinetic", "kinetic",
                         "internal", "plastic", "thermal", "viscous", "contact", "cohesive", "eroded",
                         "external", "total", "total_error_rel", "contact_pairs", "dt",
                         "intact_bonds", "broken_bonds", "eroded_elements", "eroded_mass",
                         "eroded_particle_mass"});
  for (const char* col : {"particle_com_vx", "particle_com_vy"}) series.set_units(col, "m/s");
  for (const char* col : {"particle_kinetic", "kinetic", "internal", "plastic", "thermal", "viscous",
                          "contact", "cohesive", "eroded", "external", "total"})
    series.set_units(col, energy_units);
  for (const char* col : {"total_error_rel", "contact_pairs", "intact_bonds", "broken_bonds",
                          "eroded_elements"})
    series.set_units(col, "1");
  series.set_units("time", "s");
  series.set_units("dt", "s");
  for (const char* col : {"eroded_mass", "eroded_particle_mass"})
    series.set_units(col, mass_units);
  const double beta = problem.bodies[0].material.taylor_quinney;

  const double V = problem.impact_velocity;
  const double E0 = s.energies().total();
  const double T_end = problem.end_time;
  const int every = c.output.series_every > 0
                        ? c.output.series_every
                        : std::max(1, static_cast<int>(T_end / s.time_step() / 1500.0));
  const int n_frames = write ? std::max(0, c.output.frames) : 0;
  int frames_done = 0;
  std::unique_ptr<io::PointFrameWriter> points;
  if (n_frames > 0)
    points = std::make_unique<io::PointFrameWriter>(request.out_dir, "frames.h5", "points.xdmf");
  auto write_frame = [&] {
    s.write_frame(request.out_dir);
    s.write_point_frame(*points);
    ++frames_done;
  };
  auto frame_due = [&](double t) {
    return frames_done < n_frames &&
           t >= (n_frames > 1 ? T_end * frames_done / (n_frames - 1) : 0.0) - 1e-15;
  };
  double E_scale = std::max(E0, 1e-300);
  auto sample = [&] {
    const Energies E = s.energies();
    const auto vc = s.body_com_velocity(0);
    const double W = s.external_work();
    series.append({s.time(), vc[0], vc[1], s.body_kinetic_energy(0), E.kinetic, E.stored_elastic(),
                   E.plastic, beta * E.plastic, E.viscous, E.contact, E.cohesive, E.eroded, W,
                   E.total() - E.eroded, std::abs(E.total() - E0 - W) / E_scale,
                   static_cast<double>(s.contact_pairs()), s.time_step(),
                   static_cast<double>(s.intact_bonds()), static_cast<double>(s.broken_bonds()),
                   static_cast<double>(s.n_eroded()), s.eroded_mass(), s.eroded_mass(0)});
  };

  // The time loop.
  double first_contact = -1.0, last_contact = -1.0, separated_since = -1.0;
  double max_T = s.max_temperature(), stepping_s = 0.0;
  const bool tty = request.progress;
  double next_report = 0.0;
  sample();
  if (frame_due(0.0)) write_frame();
  // Past T_end only while the outcome is unresolved: attached (a contact force
  // or an intact bond) but moving away, up to max_end_time (as the SPH run).
  bool attached = false;
  const auto go_on = [&] {
    if (s.time() < T_end) return true;
    return s.time() < problem.max_end_time && first_contact >= 0.0 && attached &&
           s.body_com_velocity(0)[1] > 0.0;
  };
  while (go_on()) {
    const auto t0 = Clock::now();
    const bool ok = s.step();
    stepping_s += seconds_since(t0);
    if (!ok) break;
    const double t = s.time();
    const bool touching = s.in_contact() || s.intact_bonds() > 0;
    attached = touching;
    if (s.in_contact()) {
      if (first_contact < 0.0) first_contact = t;
      last_contact = t;
    }
    if (first_contact >= 0.0 && !touching) {
      if (separated_since < 0.0) separated_since = t;
    } else {
      separated_since = -1.0;
    }
    if (s.n_steps() % every == 0) {
      sample();
      max_T = std::max(max_T, s.max_temperature());
    }
    if (frame_due(t)) write_frame();
    if (tty && seconds_since(wall0) >= next_report) {
      next_report = seconds_since(wall0) + 0.5;
      const double eta = seconds_since(wall0) * (T_end - t) / std::max(t, 1e-30);
      std::fprintf(stderr, "\rfem: step %lld  t = %.2f ns / %.1f ns  ETA %.0f s   ", s.n_steps(),
                   t * 1e9, T_end * 1e9, eta);
    }
    // Settled: cleanly separated, moving away, for settle_time.
    if (problem.options.settle_time > 0.0 && separated_since >= 0.0 &&
        t - separated_since >= problem.options.settle_time && s.body_com_velocity(0)[1] > 0.0)
      break;
  }
  if (tty) std::fprintf(stderr, "\n");
  sample();
  max_T = std::max(max_T, s.max_temperature());
  if (write && (frames_done < n_frames || s.time() > T_end)) write_frame();  // the final state
  if (problem.options.erosion)
    std::fprintf(stderr, "fem: %.0f m/s: eroded %s\n", V, s.erosion_summary(E0).c_str());

  // Metrics.
  rec.status = s.failed() ? "failed: " + s.failure() : "ok";
  const auto vc = s.body_com_velocity(0);
  const bool separated = separated_since >= 0.0 && vc[1] > 0.0;
  rec.bonded = !separated;
  rec.rebound_velocity_m_s = separated ? vc[1] : 0.0;
  rec.cor = separated ? vc[1] / V : 0.0;
  const auto pb = s.body_bounds(0);
  // Flattening ratio: the particle's width now over its diameter.
  rec.flattening_ratio = (problem.geometry == deck::Geometry::axisymmetric ? 2.0 * pb[2] : pb[2] - pb[0]) /
                         problem.particle_diameter;
  rec.crater_depth_m = -s.substrate_surface_min_y();
  // Penetration: depth of the particle's lowest point below the original
  // substrate surface y = 0 (at the end of the run).
  rec.penetration_depth_m = std::max(0.0, -pb[1]);
  rec.max_temperature_K = max_T;
  rec.max_eqps = s.max_eqps();
  rec.contact_time_s = first_contact >= 0.0 ? last_contact - first_contact : 0.0;
  const Energies E = s.energies();
  rec.energy.kinetic = E.kinetic;
  rec.energy.plastic = E.plastic;
  rec.energy.viscous = E.viscous;
  rec.energy.internal = E.stored_elastic();
  rec.energy.thermal = beta * E.plastic;
  rec.energy.contact = E.contact;
  rec.energy.cohesive = E.cohesive;
  rec.energy.total_error_rel = std::abs(E.total() - E0 - s.external_work()) / E_scale;
  rec.n_points = static_cast<long long>(s.n_elements());
  rec.n_steps = s.n_steps();
  rec.wall_s = seconds_since(wall0);
  rec.point_steps_per_s =
      stepping_s > 0.0 ? static_cast<double>(rec.n_points) * static_cast<double>(rec.n_steps) / stepping_s
                       : 0.0;

  if (write) {
    series.write_hdf5(request.out_dir / "series.h5");
    series.write_csv(request.out_dir / "series.csv");
    io::write_run_summary(rec, request.out_dir);  // last: marks a finished run
  }
  return rec;
}

}  // namespace cs::fem
