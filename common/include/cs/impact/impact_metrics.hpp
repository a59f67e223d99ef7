// The deformation metrics of the result record, one definition for both
// methods, computed from the material points (material_points.hpp) at the
// end of a run. `csbench`'s records and a frame read back from frames.h5 give
// the same numbers through this one function.
//
//   splat            the particle's points still attached to the deformed
//                    particle: the largest cluster of them connected through
//                    links shorter than link_length. Jet fragments and SPH
//                    particles thrown off the rim are not part of it; eroded
//                    FEM elements are not among the points at all.
//   foot radius      the splat's largest radius, max(x + a) in axisymmetry
//                    (x = r), or half-width, (max(x + a) − min(x − a))/2 in
//                    plane strain (a = half_size): for a rod (Taylor bar) the
//                    radius of its mushroomed contact end
//   flattening       lateral extent of the splat over the initial diameter D:
//                    2 × foot radius / D
//   final length     the splat's extent normal to the substrate,
//                    max(y + a) − min(y − a): a rod's final length
//   crater depth     deepest point below y = 0 of the substrate's undeformed
//                    top surface (the points with y0 + a = 0): max(0, −(y + a))
//   penetration      depth of the splat's lowest surface below y = 0:
//                    max(0, −min(y − a))
//   max T, max εp    over every material point of both bodies
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/material_points.hpp"

#include <vector>

namespace cs::impact {

struct ImpactMetrics {
  double flattening_ratio = 0.0;
  double foot_radius = 0.0;        ///< [m]
  double final_length = 0.0;       ///< [m]
  double crater_depth = 0.0;       ///< [m]
  double penetration_depth = 0.0;  ///< [m]
  double max_temperature = 0.0;    ///< [K]
  double max_eqps = 0.0;           ///< [-]
  std::size_t splat_points = 0;    ///< particle points in the splat
  std::size_t detached_points = 0; ///< particle points outside it
};

/// The substrate's points that formed its undeformed top surface, whose
/// material reached up to y = 0 (y0 + a = 0 to within 1e-9 D), in initial
/// order (x0 ascending, then index): the points crater depth reads.
std::vector<std::size_t> undeformed_top(const MaterialPoints& p, int substrate_body, double diameter);

/// Indices of the largest cluster of `body`'s points (links < link_length).
std::vector<std::size_t> splat_cluster(const MaterialPoints& p, int body);

ImpactMetrics measure_impact(const MaterialPoints& p, int particle_body, int substrate_body,
                             double diameter, deck::Geometry geometry);

}  // namespace cs::impact
