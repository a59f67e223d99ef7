// cs::fem::run(): one impact of a deck with the FEM reference, from the
// problem set-up to the result record. The time loop, the end rule, the
// outcome, the metrics and the series are the outcome layer's
// (cs/impact/impact_run.hpp), the same as for SPH; this file builds the
// solver and wraps it in an ImpactProbe.
//
// Outputs of a run directory: summary.json (the record), series.h5/.csv,
// frames.h5 + points.xdmf (the live nodes as material points, the layout the
// SPH particles use) and the element frames frame_NNNN.h5 + frames.xdmf of
// deal.II's DataOut for ParaView.
#include "cs/fem/run.hpp"

#include "cs/fem/explicit_solver.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/io/point_frames.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>

namespace cs::fem {

namespace {

/// The FEM solver as the outcome layer sees it: body 0 is the particle.
class FemProbe final : public impact::ImpactProbe {
public:
  FemProbe(ExplicitSolver& s, const Problem& p, const std::filesystem::path& out, int frames)
      : s_(s), beta_(p.bodies[0].material.taylor_quinney), out_(out) {
    if (!out.empty()) std::filesystem::create_directories(out);
    if (!out.empty() && frames > 0)
      points_ = std::make_unique<io::PointFrameWriter>(out, "frames.h5", "points.xdmf");
  }

  bool advance() override { return s_.step(); }
  std::string failure() const override { return s_.failure(); }
  double time() const override { return s_.time(); }
  double time_step() const override { return s_.time_step(); }
  long long steps() const override { return s_.n_steps(); }
  std::array<double, 2> particle_com_velocity() const override { return s_.body_com_velocity(0); }
  double particle_kinetic_energy() const override { return s_.body_kinetic_energy(0); }
  impact::ContactState contact() const override {
    return {s_.pairs_in_compression(), s_.intact_bonds(), s_.broken_bonds(), s_.bonded_length()};
  }
  impact::EnergyLedger energy() const override {
    const Energies E = s_.energies();
    impact::EnergyLedger e;
    e.kinetic = E.kinetic;
    e.internal = E.stored_elastic();
    e.plastic = E.plastic;
    e.thermal = beta_ * E.plastic;
    e.viscous = E.viscous;
    e.contact = E.contact;
    e.cohesive = E.cohesive;
    e.eroded = E.eroded;
    e.external = s_.external_work();
    e.in_model = E.total() - E.eroded;
    return e;
  }
  impact::ErosionState erosion() const override {
    return {s_.n_eroded(), s_.eroded_mass(), s_.eroded_mass(0)};
  }
  impact::MaterialPoints material_points() const override { return s_.material_points(); }
  void write_frame() override {
    if (!points_) return;
    s_.write_frame(out_);
    s_.write_point_frame(*points_);
  }

private:
  ExplicitSolver& s_;
  double beta_;
  std::filesystem::path out_;
  std::unique_ptr<io::PointFrameWriter> points_;
};

}  // namespace

io::ResultRecord run(const deck::Case& c, const io::RunRequest& request) {
  const auto wall0 = std::chrono::steady_clock::now();
  io::ResultRecord rec;
  rec.method = "fem";
  rec.case_name = c.name;
  rec.cohesion = request.cohesion;
  rec.velocity_m_s = request.velocity > 0.0 ? request.velocity : c.impact.velocity;
  rec.resolution = request.resolution > 0 ? request.resolution : c.simulation.resolution;
  rec.provenance = io::current_provenance(c.sha256);
  io::TimeSeries series = impact::make_impact_series(c.geometry);
  try {
    const Problem problem = make_problem(c, request);
    if (problem.threads > 0) omp_set_num_threads(problem.threads);
    rec.provenance.threads = omp_get_max_threads();
    ExplicitSolver solver(problem);
    rec.n_points = static_cast<long long>(solver.n_elements());
    FemProbe probe(solver, problem, request.out_dir, c.output.frames);

    impact::RunSetup setup;
    setup.end = impact::EndRule{problem.end_time, problem.max_end_time, c.simulation.settle_time};
    setup.frames = request.out_dir.empty() ? 0 : c.output.frames;
    setup.series_every = c.output.series_every;
    setup.diameter = problem.particle_diameter;
    setup.geometry = problem.geometry;
    setup.progress = request.progress;
    setup.method = "fem";
    const double e0 = probe.energy().in_model;
    impact::run_impact(probe, setup, rec, series);
    if (problem.options.erosion)
      std::fprintf(stderr, "fem: %.0f m/s: eroded %s\n", rec.velocity_m_s,
                   solver.erosion_summary(e0).c_str());
  } catch (const std::exception& ex) {
    rec.status = std::string("failed: ") + ex.what();
  }
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!request.out_dir.empty()) impact::write_impact_outputs(rec, series, request.out_dir);
  return rec;
}

}  // namespace cs::fem
