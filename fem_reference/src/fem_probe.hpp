// The FEM reference as the outcome layer sees it (cs/impact/impact_probe.hpp):
// body 0 is the particle. Frames: deal.II's element frames (frame_NNNN.h5 +
// frames.xdmf) and the live nodes as material points (frames.h5 +
// points.xdmf, the layout the SPH particles use).
#pragma once

#include "cs/fem/explicit_solver.hpp"
#include "cs/impact/impact_probe.hpp"
#include "cs/io/point_frames.hpp"

#include <filesystem>
#include <memory>

namespace cs::fem {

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
    return {s_.pairs_in_compression(), s_.intact_bonds(), s_.broken_bonds(), s_.bonded_length(),
            s_.bonded_area()};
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
    e.absorbed = E.absorbed;
    e.remap = E.remap;
    e.external = s_.external_work();
    e.in_model = E.total() - E.eroded - E.absorbed - E.remap;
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
  // The same deck writes frames or not in both runs, so points_ is set in both.
  void save(io::CheckpointWriter& ar) override {
    s_.save(ar);
    if (points_) points_->save(ar, "fem.points.");
  }
  void restore(io::CheckpointReader& ar) override {
    s_.restore(ar, points_ ? out_ : std::filesystem::path());
    if (points_) points_->resume(ar, "fem.points.");
  }

private:
  ExplicitSolver& s_;
  double beta_;
  std::filesystem::path out_;
  std::unique_ptr<io::PointFrameWriter> points_;
};

}  // namespace cs::fem
