// Small 3×3 tensor helpers shared by the material models and both solvers.
// Tensors are always 3×3 so that plane-strain σzz and axisymmetric hoop terms
// fit the same code (DESIGN.md, "The one materials interface").
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace cs::mat {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// Deviatoric part a − tr(a)/3 I.
inline Mat3 deviator(const Mat3& a) {
  return a - (a.trace() / 3.0) * Mat3::Identity();
}

/// Double contraction a : b = a_ij b_ij.
inline double double_dot(const Mat3& a, const Mat3& b) {
  return (a.array() * b.array()).sum();
}

/// von Mises equivalent of a deviatoric tensor s: sqrt(3/2 s:s) = sqrt(3 J2).
inline double von_mises(const Mat3& s) { return std::sqrt(1.5 * double_dot(s, s)); }

}  // namespace cs::mat
