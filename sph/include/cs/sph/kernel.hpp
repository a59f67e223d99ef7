// Cubic B-spline kernel in two dimensions (Monaghan & Lattanzio 1985; seed
// Eq. 3 with the 2D normalisation 10/(7πh²) instead of the printed 3D 1/(πh³)):
//
//   W(r, h) = 10/(7πh²) · { 1 − 3/2 q² + 3/4 q³   0 ≤ q < 1
//                          { 1/4 (2 − q)³         1 ≤ q < 2      q = r/h
//                          { 0                    q ≥ 2
#pragma once

#include <algorithm>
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
    double w, f;
    evaluate(r, w, f);
    return w;
  }

  /// (dW/dr)/r, so that ∇_i W_ij = (x_i − x_j) · gradient_factor(r_ij); finite at r → 0.
  double gradient_factor(double r) const {
    double w, f;
    evaluate(r, w, f);
    return f;
  }

  /// W(r) and (dW/dr)/r together, without branches: both polynomial pieces
  /// are computed and selected, so that the pair loops (where q < 1 and
  /// 1 ≤ q < 2 alternate at random) do not pay branch mispredictions, and a
  /// list entry beyond the support (q ≥ 2) gives exact zeros. Same arithmetic
  /// per piece as the case form in the header comment, so the values are
  /// bitwise those of it.
  void evaluate(double r, double& w, double& f) const {
    const double q = r * inv_h_;
    const double t = std::max(2.0 - q, 0.0);
    const double scale = norm_ * inv_h_ * inv_h_;
    const bool inner = q < 1.0;
    const double w_inner = norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double w_outer = norm_ * 0.25 * t * t * t;
    const double f_inner = scale * (-3.0 + 2.25 * q);
    // q > 0 in the outer piece; the guard only keeps q = 0 from dividing by zero.
    const double f_outer = -scale * 0.75 * t * t / std::max(q, 1.0);
    w = inner ? w_inner : w_outer;
    f = inner ? f_inner : f_outer;
  }

private:
  double h_, inv_h_, norm_;
};

}  // namespace cs::sph
