// Particle data in structure-of-arrays layout (one array per field, index =
// particle, Cabana-like) and the bodies that own contiguous index ranges
// (SPHinXsys-like: a body = particles + its material).
#pragma once

#include "cs/deck/geometry.hpp"
#include "cs/mat/material_model.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cs::sph {

/// Kinematic constraint of one particle.
enum class Constraint : std::uint8_t {
  free = 0,
  fixed = 1,     ///< v = 0 (substrate base)
  roller_x = 2,  ///< vx = 0 (substrate sides; uniaxial-strain verification)
};

/// The particles. Plane strain: masses and energies per unit depth [kg/m,
/// J/m]. Axisymmetric (x = r ≥ 0, y = z): each particle is a ring about the
/// z axis, its mass the ring's, 2π r ρ0 A [kg], and energies are those of
/// the whole body of revolution [J].
struct ParticleData {
  std::vector<double> x, y;               ///< position [m]
  std::vector<double> vx, vy;             ///< velocity [m/s]
  std::vector<double> ax, ay;             ///< acceleration [m/s²]
  std::vector<double> x0, y0;             ///< initial position [m]
  std::vector<double> mass;               ///< [kg/m]; axisymmetric: ring mass [kg]
  std::vector<double> rho;                ///< density [kg/m³]
  std::vector<double> sound_speed;        ///< longitudinal sound speed [m/s]
  std::vector<double> sxx, sxy, syy, szz; ///< Cauchy stress σ = s − pI [Pa]
  std::vector<double> plastic_work;       ///< cumulative plastic work [J/m]
  std::vector<double> viscous_work;       ///< cumulative artificial viscosity + stress heating [J/m]
  std::vector<std::uint8_t> body;         ///< owning body index
  std::vector<Constraint> constraint;
  std::vector<mat::PointState> state;     ///< material state (deviatoric stress, p, εp, T, D, e)

  std::size_t size() const { return x.size(); }

  /// Every field, for run checkpoints (cs/io/checkpoint.hpp).
  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    ar(at + "x", x), ar(at + "y", y), ar(at + "vx", vx), ar(at + "vy", vy);
    ar(at + "ax", ax), ar(at + "ay", ay), ar(at + "x0", x0), ar(at + "y0", y0);
    ar(at + "mass", mass), ar(at + "rho", rho), ar(at + "sound_speed", sound_speed);
    ar(at + "sxx", sxx), ar(at + "sxy", sxy), ar(at + "syy", syy), ar(at + "szz", szz);
    ar(at + "plastic_work", plastic_work), ar(at + "viscous_work", viscous_work);
    ar(at + "body", body), ar(at + "constraint", constraint), ar(at + "state", state);
  }

  /// After a restore: empty when every field has `n` entries and every
  /// particle's body is one of the `bodies`.
  std::string restored_fault(std::size_t n, std::size_t bodies) const {
    for (std::size_t s : {x.size(), y.size(), vx.size(), vy.size(), ax.size(), ay.size(), x0.size(),
                          y0.size(), mass.size(), rho.size(), sound_speed.size(), sxx.size(),
                          sxy.size(), syy.size(), szz.size(), plastic_work.size(),
                          viscous_work.size(), body.size(), constraint.size(), state.size()})
      if (s != n) return "sph.particles has not the run's " + std::to_string(n) + " particles";
    for (int b : body)
      if (b < 0 || static_cast<std::size_t>(b) >= bodies) return "sph.particles.body names no body";
    return {};
  }
};

/// A body: a contiguous range of particles made of one material.
struct Body {
  std::string name;
  std::size_t begin = 0, end = 0;  ///< particle index range [begin, end)
  mat::MaterialModel model;
  double initial_temperature = 300.0;

  std::size_t size() const { return end - begin; }
};

/// All particles of a simulation on one lattice spacing, in one geometry.
class ParticleSystem {
public:
  explicit ParticleSystem(double spacing,
                          deck::Geometry geometry = deck::Geometry::plane_strain)
      : spacing_(spacing), geometry_(geometry) {}

  /// Opens a new body; particles added afterwards belong to it. Returns its index.
  int add_body(std::string name, const mat::MaterialModel& model, double temperature);

  /// Adds one particle of `area` (default dx²) at reference density to the
  /// last body: mass ρ0 × area, or the ring's ρ0 × area × 2π|x| in axisymmetry.
  void add_particle(double x, double y, double vx, double vy,
                    Constraint constraint = Constraint::free, double area = 0.0);

  double spacing() const { return spacing_; }
  bool axisymmetric() const { return geometry_ == deck::Geometry::axisymmetric; }
  std::size_t size() const { return particles.size(); }
  int body_count() const { return static_cast<int>(bodies.size()); }

  ParticleData particles;
  std::vector<Body> bodies;

private:
  double spacing_;
  deck::Geometry geometry_;
};

}  // namespace cs::sph
