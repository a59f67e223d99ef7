// Cubic B-spline kernel in two dimensions (Monaghan & Lattanzio 1985; seed
// Eq. 3 with the 2D normalisation 10/(7πh²) instead of the printed 3D 1/(πh³)):
//
//   W(r, h) = 10/(7πh²) · { 1 − 3/2 q² + 3/4 q³   0 ≤ q < 1
//                          { 1/4 (2 − q)³         1 ≤ q < 2      q = r/h
//                          { 0                    q ≥ 2
#pragma once

#include <cmath>

namespace cs::sph {

class CubicSplineKernel2D {
public:
  explicit CubicSplineKernel2D(double h)
      : h_(h), inv_h_(1.0 / h), norm_(10.0 / (7.0 * M_PI * h * h)) {}

  double smoothing_length() const { return h_; }
  /// Support radius 2h.
  double support() const { return 2.0 * h_; }

  /// W(r).
  double value(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm_ * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// (dW/dr)/r, so that ∇_i W_ij = (x_i − x_j) · gradient_factor(r_ij); finite at r → 0.
  double gradient_factor(double r) const {
    const double q = r * inv_h_;
    const double scale = norm_ * inv_h_ * inv_h_;
    if (q < 1.0) return scale * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -scale * 0.75 * t * t / q;
    }
    return 0.0;
  }

private:
  double h_, inv_h_, norm_;
};

}  // namespace cs::sph
