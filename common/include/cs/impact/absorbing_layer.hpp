// The absorbing layer of the substrate: one definition for both methods.
//
// The 7 D × 7 D substrate of the seed deck stands for a semi-infinite one.
// Without a layer, the waves its base and sides reflect (round trip
// 2 × 7 D / c_L = 54 ns in the seed case) return while the particle is still
// in contact or held by its bonds and kick it off again, so the outcome flips
// between neighbouring velocities (results/README.md, cor_numerics.md). The
// layer damps the velocity of the substrate's material inside a band of width
// w along its base and sides (not along the axis in axisymmetry):
//
//   dv/dt = −k(d) v,   k(d) = s · (c_L / w) · (d / w)²,   d = w − distance to the boundary,
//
// a quadratic ramp from 0 at the inner edge to s c_L / w at the boundary, so
// that the layer itself reflects little (Israeli & Orszag 1981, J. Comput.
// Phys. 41, 115: a smoothly ramped sponge). Each step multiplies the velocity
// by exp(−k Δt), which is stable for any Δt, and books the kinetic energy it
// removes, ½ m |v|² (1 − exp(−2 k Δt)), as the ledger's `absorbed` sink.
//
// The SPH applies it to its substrate particles (sph/src/impact_setup.cpp),
// the FEM to its substrate nodes (fem_reference/src/absorbing_layer.cpp),
// each at the positions it starts from.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace cs::impact {

/// A deck's default layer width, in particle diameters ([substrate] absorbing_width).
inline constexpr double kAbsorbingWidthInDiameters = 2.0;

struct AbsorbingLayer {
  double width = 0.0;     ///< w [m]; 0 = off (a reflecting substrate)
  double strength = 1.0;  ///< s: the peak damping rate in units of c_L / w

  bool enabled() const { return width > 0.0; }

  /// k [1/s] at `to_boundary` [m] from the nearest absorbing boundary, in a
  /// material of longitudinal wave speed c_L [m/s]; 0 outside the layer.
  double rate(double to_boundary, double c_L) const {
    const double depth = width - to_boundary;
    if (!(width > 0.0) || !(depth > 0.0)) return 0.0;
    const double peak = strength * c_L / width;
    return peak * (depth / width) * (depth / width);
  }

  /// The distance from (x, y) to the absorbing boundaries of a substrate that
  /// spans x ∈ [left, right] above its base y = bottom: the base and both
  /// sides, or in axisymmetry (left = the axis) the base and the outer side.
  static double to_boundary(double x, double y, double left, double right, double bottom,
                            bool axisymmetric) {
    const double to_left = axisymmetric ? std::numeric_limits<double>::infinity() : x - left;
    return std::min({y - bottom, to_left, right - x});
  }
};

}  // namespace cs::impact
