// The SPH solver as the outcome layer sees it (cs/impact/impact_probe.hpp):
// a few read-outs of the solver, the material points and the frames.
#pragma once

#include "cs/impact/impact_probe.hpp"
#include "cs/sph/frame_writer.hpp"
#include "cs/sph/material_points.hpp"
#include "cs/sph/solver.hpp"

#include <filesystem>
#include <memory>

namespace cs::sph {

class SphProbe final : public impact::ImpactProbe {
public:
  SphProbe(Solver& s, int particle_body, const std::filesystem::path& out, int frames)
      : s_(s), pb_(particle_body) {
    if (!out.empty()) std::filesystem::create_directories(out);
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
    return {s_.touching_contacts(), c.intact_bonds(), c.broken_bonds(), c.bonded_length(),
            c.bonded_area()};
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

  // The same deck writes frames or not in both runs, so frames_ is set in both.
  void save(io::CheckpointWriter& ar) override {
    s_.checkpoint(ar);
    if (frames_) frames_->save(ar, "sph.frames.");
  }
  void restore(io::CheckpointReader& ar) override {
    s_.checkpoint(ar);
    if (frames_) frames_->resume(ar, "sph.frames.");
  }

private:
  Solver& s_;
  int pb_;
  std::unique_ptr<FrameWriter> frames_;
};

}  // namespace cs::sph
