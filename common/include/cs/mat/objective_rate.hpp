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

/// s rotated with the material over the step: Q s Qᵀ.
inline Mat3 rotate_objectively(const Mat3& s, const Mat3& dW) {
  const Mat3 Q = hughes_winget_rotation(dW);
  return Q * s * Q.transpose();
}

}  // namespace cs::mat
