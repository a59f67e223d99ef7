// A frictionless rigid wall under one body: the plane y = y_wall (a rigid
// substrate's top surface). Each particle of the body is pressed by the
// penalty law of the particle pairs (contact.hpp) as if a wall particle sat
// directly under it, its centre d0/2 below the surface: for a gap
// g = y − y_wall between the particle's centre and the surface, r = g + d0/2
// and f_y = k (d0 − r) for r < d0 (the particle's lower surface, d0/2 below
// its centre, has reached the wall), stored energy ½ k (d0 − r)². The force is
// normal to the plane, so the wall carries no friction: a rod's foot spreads
// over it freely (the Taylor bar), where a wall of fixed particles acts like
// a washboard on the sliding contact. Axisymmetric: per ring, × 2π r.
#pragma once

#include "cs/sph/contact.hpp"
#include "cs/sph/particle_system.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cs::sph {

class RigidWall {
public:
  RigidWall() = default;
  RigidWall(int body, PenaltyContact penalty, double y_wall, bool rings)
      : body_(body), penalty_(penalty), y_wall_(y_wall), rings_(rings) {}

  /// Forces and energies of the body's particles at the current positions.
  void compute_forces(const ParticleSystem& s);
  /// Adds particle i's wall force to fy [N/m; N on a ring].
  void gather(std::size_t i, int body, double& fy) const {
    if (body == body_) fy += fy_[i - begin_];
  }

  std::size_t touching() const;
  double energy() const;

  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "fy", fy_), ar(at + "energy", energy_), ar(at + "touching", touching_);
    ar(at + "begin", begin_);
  }

private:
  int body_ = 0;
  PenaltyContact penalty_;
  double y_wall_ = 0.0;
  bool rings_ = false;
  std::size_t begin_ = 0;
  std::vector<double> fy_, energy_;
  std::vector<std::uint8_t> touching_;
};

}  // namespace cs::sph
