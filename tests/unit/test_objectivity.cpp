// Hughes–Winget objective rotation: a pure spin leaves every stress invariant
// unchanged and turns the stress by the Cayley angle 2 atan(ω Δt / 2).
#include "cs/mat/material_library.hpp"
#include "cs/mat/material_model.hpp"
#include "cs/mat/objective_rate.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

using namespace cs::mat;

namespace {
Mat3 spin_z(double angle) {
  Mat3 w = Mat3::Zero();
  w(0, 1) = -angle;
  w(1, 0) = angle;
  return w;
}
Mat3 rotation_z(double phi) {
  Mat3 r = Mat3::Identity();
  r(0, 0) = std::cos(phi); r(0, 1) = -std::sin(phi);
  r(1, 0) = std::sin(phi); r(1, 1) = std::cos(phi);
  return r;
}
}  // namespace

TEST(Objectivity, RotationIsOrthogonalCayleyTransform) {
  const double theta = 0.3;
  const Mat3 Q = hughes_winget_rotation(spin_z(theta));
  EXPECT_LT((Q * Q.transpose() - Mat3::Identity()).norm(), 1e-15);
  EXPECT_LT((Q - rotation_z(2.0 * std::atan(0.5 * theta))).norm(), 1e-15);
}

TEST(Objectivity, PureSpinLeavesInvariantsUnchanged) {
  const MaterialModel model(find_material("aluminium-seed"));
  PointState st = model.initial_state(300.0);
  st.s << 50e6, 20e6, 5e6, 20e6, -30e6, -8e6, 5e6, -8e6, -20e6;  // deviatoric
  st.p = 1e8;
  st.e_int = 1e3;
  const Eigen::Vector3d eig0 = Eigen::SelfAdjointEigenSolver<Mat3>(st.s).eigenvalues();
  const double vm0 = von_mises(st.s);
  PointIncrement inc;
  inc.dt = 1e-9;
  inc.rho = 2710.0 * (1.0 + (1e8 - 1.97 * 2710.0 * 1e3) / (2710.0 * 5386.0 * 5386.0));
  Mat3 w = Mat3::Zero();
  w(0, 1) = -0.01; w(1, 0) = 0.01; w(0, 2) = 0.004; w(2, 0) = -0.004; w(1, 2) = 0.002; w(2, 1) = -0.002;
  inc.dW = w;
  for (int i = 0; i < 1000; ++i) model.update(inc, st);  // ≈ 10 rad of rigid spin
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Mat3>(st.s).eigenvalues();
  EXPECT_NEAR(von_mises(st.s), vm0, 1e-12 * vm0);
  EXPECT_LT((eig - eig0).norm(), 1e-12 * vm0);
  EXPECT_NEAR(st.s.trace(), 0.0, 1e-6);
  EXPECT_EQ(st.eqps, 0.0);
}

TEST(Objectivity, SpinTurnsStressWithTheMaterial) {
  const double theta = 1e-3;
  const int n = 500;
  Mat3 s = Mat3::Zero();
  s(0, 0) = 1e8; s(1, 1) = -1e8;
  const Mat3 s0 = s;
  for (int i = 0; i < n; ++i) s = rotate_objectively(s, spin_z(theta));
  const Mat3 R = rotation_z(n * 2.0 * std::atan(0.5 * theta));
  EXPECT_LT((s - R * s0 * R.transpose()).norm(), 1e-6 * s0.norm());
}

// The closed form for a spin in the x–y plane (every 2D step) is the same
// Cayley rotation as the general (I − ΔW/2)⁻¹(I + ΔW/2): equal to round-off
// on a full symmetric stress, for small and large spins of either sign.
TEST(Objectivity, PlanarSpinClosedFormEqualsGeneralRotation) {
  Mat3 s;
  s << 50e6, 20e6, 5e6, 20e6, -30e6, -8e6, 5e6, -8e6, -20e6;
  for (const double theta : {1e-9, -3e-4, 0.02, -0.7, 2.5}) {
    const Mat3 Q = hughes_winget_rotation(spin_z(theta));
    const Mat3 general = Q * s * Q.transpose();
    EXPECT_LT((rotate_objectively(s, spin_z(theta)) - general).norm(), 1e-15 * s.norm())
        << "spin " << theta;
  }
}
