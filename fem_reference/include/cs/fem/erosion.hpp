// Element erosion of the explicit solver: the criterion that decides when an
// element leaves the model, and the ledger that books what it takes with it.
//
// A pure Lagrangian mesh cannot follow the jet that forms at the contact edge
// of a cold-spray impact (seed paper, Sect. 1: FEM's "invalid results and
// early end"): the elements there are sheared into slivers or fold over. The
// usual remedy of explicit codes is to delete such elements and let the rest
// of the model run on (LS-DYNA *MAT_ADD_EROSION and the DTMIN erosion of
// *CONTROL_TERMINATION / ERODE = 1 of *CONTROL_TIMESTEP; Abaqus/Explicit
// element deletion). Erosion removes mass and energy, so it is only honest
// when the removed amounts are booked and reported: an eroded element takes
// its internal energy and the kinetic energy of its share of the nodal
// masses, and the energy balance counts both as a sink (Belytschko, Liu &
// Moran 2000, §6.5 on energy balance checks; LS-DYNA's "eroded internal" and
// "eroded kinetic" energies in GLSTAT).
//
// The criterion is geometric and stated per element, from the state after a
// step (x^{n+1}):
//   distortion:  J_min/J_max < erosion_jacobian_ratio, the ratio of the
//                smallest to the largest Gauss-point det J. It is 1 for any
//                parallelogram and falls to 0 when a corner folds (the
//                precursor of inversion that the Δt halvings cannot cure);
//   time step:   the element's geometric stable step l/c_L0 (characteristic
//                length over the reference longitudinal wave speed) <
//                erosion_dt_ratio × the smallest initial one (DTMIN erosion,
//                without the bulk-viscosity share of the step, which spikes
//                for one step where a contact impulse first hits an element):
//                a crushed or sheared sliver that would stall the whole run;
//   inversion:   det J ≤ 0 after the Δt halvings of a step (the last resort);
//   strain:      mean εp > erosion_eqps when that key is set (> 0);
//   damage:      mean JC damage ≥ 1, only when the deck degrades the stress
//                with damage (simulation.damage_degradation = true): with damage
//                as an indicator (the seed's setting, its Fig. 4 colours D ≥ 1)
//                a damaged element is still a solid and stays.
// This header is deal.II-free (the tests include it).
#pragma once

#include <array>
#include <cstddef>
#include <string>

namespace cs::fem {

enum class ErosionCause : int { none = 0, distortion, time_step, inversion, strain, damage };
constexpr int n_erosion_causes = 6;

const char* to_string(ErosionCause cause);

/// The thresholds of the criterion (from the [fem] section).
struct ErosionCriterion {
  double min_jacobian_ratio = 0.05;  ///< J_min/J_max below which an element goes
  double min_dt_ratio = 0.05;       ///< element stable step / smallest initial one
  double max_eqps = 0.0;            ///< mean εp above which an element goes; 0: off
  bool damage = false;              ///< mean JC damage ≥ 1 erodes (degradation mode only)
};

/// The cause for which an element with these measures erodes (none: it stays).
ErosionCause erosion_cause(const ErosionCriterion& c, double jacobian_ratio, double dt_ratio,
                           double mean_eqps, double mean_damage);

/// The faces an erosion exposes: the local nodes (a, b) of edge k of a Q1
/// element (deal.II lexicographic order; edges 0–1, 1–3, 3–2, 2–0), ordered
/// so that (t_y, −t_x), t = x_b − x_a, points out of the element. The order
/// comes from the element's turning sense in its initial configuration x0,
/// which no live element changes (a corner that folds erodes it), not from
/// where its centroid lies now: a sheared jet-root element can be re-entrant
/// with every Gauss point's det J > 0, and then its centroid can lie outside
/// one of its own edges. Oriented by the centroid, such a face turned its
/// normal into its own body, and the frictionless penalty then pulled the
/// other body onto it (FEM, RZ, r = 40, 500 m/s: the particle, rebounding at
/// 22 m/s, was pulled back into its crater).
std::array<int, 2> outward_edge(const std::array<std::array<double, 2>, 4>& x0, int k);

/// What erosion has removed so far.
struct ErosionLedger {
  std::size_t elements = 0;
  std::array<std::size_t, n_erosion_causes> by_cause{};
  double mass = 0.0;              ///< element mass [kg/m or kg]
  std::array<double, 2> body_mass{};  ///< of which per body (0 particle, 1 substrate)
  double kinetic = 0.0;           ///< kinetic energy of the removed nodal mass
  double internal = 0.0;          ///< internal energy of the eroded elements (elastic + heat)
  double dissipated = 0.0;        ///< of which plastic and viscous heat (counted in those sums)

  void book(ErosionCause cause, int body, double element_mass, double ke, double e_int, double heat) {
    ++elements;
    ++by_cause[static_cast<int>(cause)];
    mass += element_mass;
    body_mass[body == 0 ? 0 : 1] += element_mass;
    kinetic += ke;
    internal += e_int;
    dissipated += heat;
  }
  double energy() const { return kinetic + internal; }
  /// "12 elements (distortion 8, time step 4), 1.2 % of the particle's mass,
  /// 0.01 % of the substrate's, 2.5 % of E0"
  std::string summary(const std::array<double, 2>& body_masses, double E0) const;
};

}  // namespace cs::fem
