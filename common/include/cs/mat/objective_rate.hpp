// Hughes–Winget incrementally objective rotation (Hughes & Winget 1980,
// Int. J. Numer. Meth. Eng. 15:1862). With the spin increment ΔW = skew(L) Δt,
// Q = (I − ΔW/2)⁻¹ (I + ΔW/2) is exactly orthogonal (a Cayley transform), so the
// rotated stress Q s Qᵀ keeps every invariant of s.
#pragma once

#include "cs/mat/tensor.hpp"

#include <Eigen/LU>

namespace cs::mat {

/// Rotation of the Hughes–Winget update for a spin increment dW (skew).
inline Mat3 hughes_winget_rotation(const Mat3& dW) {
  const Mat3 I = Mat3::Identity();
  return (I - 0.5 * dW).inverse() * (I + 0.5 * dW);
}

/// s (symmetric) rotated with the material over the step: Q s Qᵀ. A spin in
/// the x–y plane only (every 2D step, plane strain and axisymmetric) takes the
/// closed form of the same Cayley transform: with a = ΔW_xy/2, Q is the
/// rotation [[c, s], [−s, c]] about z with c = (1 − a²)/(1 + a²), s = 2a/(1 + a²).
inline Mat3 rotate_objectively(const Mat3& s, const Mat3& dW) {
  if (dW(0, 2) == 0.0 && dW(1, 2) == 0.0) {
    const double a = 0.5 * dW(0, 1), inv = 1.0 / (1.0 + a * a);
    const double c = (1.0 - a * a) * inv, sn = 2.0 * a * inv;
    const double cc = c * c, ss = sn * sn, cs = c * sn;
    Mat3 r;
    r(0, 0) = cc * s(0, 0) + 2.0 * cs * s(0, 1) + ss * s(1, 1);
    r(1, 1) = ss * s(0, 0) - 2.0 * cs * s(0, 1) + cc * s(1, 1);
    r(0, 1) = r(1, 0) = cs * (s(1, 1) - s(0, 0)) + (cc - ss) * s(0, 1);
    r(0, 2) = r(2, 0) = c * s(0, 2) + sn * s(1, 2);
    r(1, 2) = r(2, 1) = c * s(1, 2) - sn * s(0, 2);
    r(2, 2) = s(2, 2);
    return r;
  }
  const Mat3 Q = hughes_winget_rotation(dW);
  return Q * s * Q.transpose();
}

}  // namespace cs::mat
