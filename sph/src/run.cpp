// cs::sph::run(): one impact of a deck with the SPH solver, from the set-up to
// the result record. The time loop, the end rule, the outcome, the metrics
// and the series are the outcome layer's (cs/impact/impact_run.hpp), the same
// as for the FEM reference; this file builds the solver and wraps it in an
// ImpactProbe.
#include "cs/sph/run.hpp"

#include "cs/impact/impact_run.hpp"
#include "cs/sph/frame_writer.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/material_points.hpp"
#include "cs/sph/solver.hpp"
#include "cs/sph/sph_options.hpp"

#include <omp.h>

#include <chrono>
#include <memory>

namespace cs::sph {

namespace {

/// The SPH solver as the outcome layer sees it.
class SphProbe final : public impact::ImpactProbe {
public:
  SphProbe(Solver& s, int particle_body, const std::filesystem::path& out, int frames)
      : s_(s), pb_(particle_body) {
    if (!out.empty() && frames > 0) frames_ = std::make_unique<FrameWriter>(out);
  }

  bool advance() override { return s_.step(); }
  std::string failure() const override { return s_.failure(); }
  double time() const override { return s_.time(); }
  double time_step() const override { return s_.dt(); }
  long long steps() const override { return s_.steps(); }
  std::array<double, 2> particle_com_velocity() const override { return s_.com_velocity(pb_); }
  double particle_kinetic_energy() const override { return s_.kinetic_energy(pb_); }
  impact::ContactState contact() const override {
    const ContactInterface& c = s_.contact();
    const std::size_t intact = c.intact_bonds();
    return {c.touching_pairs(), intact, c.broken_bonds(),
            static_cast<double>(intact) * s_.system().spacing()};
  }
  impact::EnergyLedger energy() const override {
    const EnergyState E = s_.energy();
    impact::EnergyLedger e;
    e.kinetic = E.kinetic;
    e.internal = E.stored;
    e.plastic = E.plastic;
    e.thermal = E.thermal;
    e.viscous = E.viscous;
    e.contact = E.contact;
    e.cohesive = E.cohesive;
    e.absorbed = E.absorbed;
    e.in_model = E.total();
    return e;
  }
  impact::MaterialPoints material_points() const override {
    return sph::material_points(s_.system(), 2.0 * s_.smoothing_length());
  }
  void write_frame() override {
    if (!frames_) return;
    const ParticleSystem& sys = s_.system();
    frames_->write(sys.particles, material_points(), s_.contact().bond_state(sys.size()), s_.time());
  }

private:
  Solver& s_;
  int pb_;
  std::unique_ptr<FrameWriter> frames_;
};

}  // namespace

io::ResultRecord run(const deck::Case& c, const io::RunRequest& req) {
  const auto wall0 = std::chrono::steady_clock::now();
  io::ResultRecord rec;
  rec.method = "sph";
  rec.case_name = c.name;
  rec.velocity_m_s = req.velocity > 0.0 ? req.velocity : c.impact.velocity;
  rec.resolution = req.resolution > 0 ? req.resolution : c.simulation.resolution;
  rec.cohesion = req.cohesion;
  if (req.threads > 0) omp_set_num_threads(req.threads);
  rec.provenance = io::current_provenance(c.sha256);
  rec.provenance.threads = omp_get_max_threads();
  io::TimeSeries series = impact::make_impact_series(c.geometry);
  try {
    if (c.geometry != deck::Geometry::plane_strain)
      throw std::invalid_argument(std::string("the SPH solver is plane strain only, the deck asks for ") +
                                  deck::to_string(c.geometry));
    const SphOptions opt = parse_sph_options(c);
    ImpactSetup setup = build_impact(c, opt, rec.velocity_m_s, rec.resolution, rec.cohesion);
    std::vector<double> damping = std::move(setup.damping_rate);
    Solver solver(std::move(setup.system), opt, setup.contact, setup.domain);
    if (opt.absorbing_width > 0.0) solver.set_absorbing_layer(std::move(damping));
    rec.n_points = static_cast<long long>(solver.system().size());
    if (!req.out_dir.empty()) std::filesystem::create_directories(req.out_dir);
    SphProbe probe(solver, setup.particle_body, req.out_dir, c.output.frames);

    impact::RunSetup run;
    run.end = impact::EndRule::from(c.simulation);
    run.frames = req.out_dir.empty() ? 0 : c.output.frames;
    run.series_every = c.output.series_every;
    run.particle_body = setup.particle_body;
    run.substrate_body = setup.substrate_body;
    run.diameter = setup.diameter;
    run.geometry = c.geometry;
    run.progress = req.progress;
    run.method = "sph";
    impact::run_impact(probe, run, rec, series);
  } catch (const std::exception& ex) {
    rec.status = std::string("failed: ") + ex.what();
  }
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!req.out_dir.empty()) impact::write_impact_outputs(rec, series, req.out_dir);
  return rec;
}

}  // namespace cs::sph
