// Cubic B-spline kernel in 2D: normalisation 10/(7πh²) (not the seed's printed
// 3D 1/(πh³)), compact support 2h, gradient = dW/dr, and the lattice sums an
// SPH interpolation relies on.
#include "cs/sph/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using cs::sph::CubicSplineKernel2D;

TEST(SphKernel, IntegratesToOneInTwoDimensions) {
  const double h = 1.7e-6;
  const CubicSplineKernel2D w(h);
  // ∫ W 2πr dr by the midpoint rule.
  const int n = 20000;
  const double dr = 2.0 * h / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    sum += w.value(r) * 2.0 * M_PI * r * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(w.value(0.0), 10.0 / (7.0 * M_PI * h * h));
  EXPECT_EQ(w.value(2.0 * h), 0.0);
  EXPECT_EQ(w.gradient_factor(2.0 * h), 0.0);
}

TEST(SphKernel, GradientFactorIsDerivativeOverRadius) {
  const double h = 1.0;
  const CubicSplineKernel2D w(h);
  for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
    const double e = 1e-6;
    const double dwdr = (w.value(r + e) - w.value(r - e)) / (2.0 * e);
    EXPECT_NEAR(w.gradient_factor(r) * r, dwdr, 1e-7) << "r = " << r;
  }
}

TEST(SphKernel, LatticeSumsAreConsistent) {
  // Square lattice, h/dx = 1.3: Σ V W ≈ 1 and −Σ V r⊗∇W ≈ I (the matrix the
  // kernel-gradient correction inverts).
  const double dx = 1.0, h = 1.3;
  const CubicSplineKernel2D w(h);
  double sum = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) {
      const double x = -i * dx, y = -j * dx;  // x_i − x_j with x_i at the origin
      const double r = std::hypot(x, y);
      sum += w.value(r) * dx * dx;
      const double f = w.gradient_factor(r);
      mxx -= dx * dx * x * x * f;
      mxy -= dx * dx * x * y * f;
      myy -= dx * dx * y * y * f;
    }
  EXPECT_NEAR(sum, 1.0, 0.01);
  EXPECT_NEAR(mxx, 1.0, 0.02);  // 1.0105 at h/dx = 1.3: the lattice error B corrects
  EXPECT_NEAR(myy, 1.0, 0.02);
  EXPECT_NEAR(mxy, 0.0, 1e-12);
}

}  // namespace
