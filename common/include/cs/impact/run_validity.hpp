// Whether a run's numbers are measurements, decided once for both methods and
// written into the record (summary.json, "validity"), so that every table
// reads the same verdict instead of deciding it again:
//
//   E0                the energy in the model at t = 0 (the budget's own
//                     reference: the particle's ½ m V², the substrate at rest)
//   rebound energy    COR² E0, what the particle carries away (½ m v_reb²)
//   error / rebound   the budget error over the rebound energy: an energy
//                     error of 1 % of E0 is harmless at 700 m/s with no
//                     rebound and swamps a COR of 0.05 (COR² = 0.25 %)
//   tangled           a particle point lies more than half a spacing (D/r/2)
//                     inside the substrate: under its surface by more than
//                     half a spacing plus the point's own half size. The
//                     bodies have gone through each other; the contact no
//                     longer holds them apart (SPH's pair contact keeps
//                     centres apart, not surfaces; FEM's node-to-segment
//                     search does not reach half an element behind a face).
//   crater lost       points of the substrate's undeformed top under the
//                     splat (|x0| <= foot radius) have eroded: the crater is
//                     then read on what survived, not on the surface.
//
// The substrate's surface is the polyline through the tops (y + a) of its
// undeformed-top points (those with y0 + a = 0, the crater depth's points) in
// initial order, continued flat to the axis in axisymmetry. Where top points
// eroded it bridges the gap; there the surface is unknown, and a particle
// point nearest a bridge is not judged.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/impact_metrics.hpp"
#include "cs/impact/material_points.hpp"
#include "cs/io/result_record.hpp"

#include <vector>

namespace cs::impact {

/// The initial radii (x0) of those points, ascending: what a run keeps from
/// t = 0 to tell later which of them eroded.
std::vector<double> top_initial_positions(const MaterialPoints& p, int substrate_body,
                                          double diameter);

/// What the validity verdict needs of a run besides its end state.
struct ValidityInputs {
  int particle_body = 0, substrate_body = 1;
  double diameter = 0.0;
  double spacing = 0.0;  ///< D / resolution
  deck::Geometry geometry = deck::Geometry::plane_strain;
  double initial_energy = 0.0;  ///< E0
  double cor = 0.0;
  double energy_error_rel = 0.0;  ///< the budget error over E0
  double foot_radius = 0.0;       ///< the splat's (ImpactMetrics)
};

/// The verdict on the points `p` (see above); `initial_top` is
/// top_initial_positions at t = 0.
io::Validity assess_validity(const MaterialPoints& p, const ValidityInputs& in,
                             const std::vector<double>& initial_top);

}  // namespace cs::impact
