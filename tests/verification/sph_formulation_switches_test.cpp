// The three formulation switches of the SPH solver that the other tests leave
// at their defaults, each against a hand-computed or analytic value:
//
//   density = summation  ρ_i = Σ_j m_j W_ij over the particle's own body (seed Eq. 4)
//   xsph_epsilon         x_i drifts with v_i + ε Σ_j (m_j/ρ̄_ij)(v_j − v_i) W_ij (Monaghan 1989)
//   av_balsara           Π_ij scaled by ½(f_i + f_j), f = |∇·v|/(|∇·v| + |∇×v| + 10⁻⁴ c/h)
//                        (Balsara 1995)
//
// The reference values are computed here from the printed formulas with a
// kernel written out again in this file (not cs::sph::CubicSplineKernel2D), so
// a wrong constant in the solver's kernel would show as well. Where a test
// says "would fail if …", the alternative value is computed and checked to lie
// far outside the tolerance, so the assertion has teeth.
#include "cs/deck/case_deck.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <vector>

namespace {

using namespace cs::sph;

// Cubic B-spline in 2D, written out independently: 10/(7πh²){1 − 3/2q² + 3/4q³; ¼(2 − q)³; 0}.
double cubic_w(double r, double h) {
  const double q = r / h, norm = 10.0 / (7.0 * M_PI * h * h);
  if (q < 1.0) return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) return norm * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
  return 0.0;
}

// Σ over an infinite square lattice of spacing a of a² W(|k| a, h), i.e. the
// summation density of an interior particle in units of m/a² (|k| ≤ 2h/a suffices).
double lattice_sum(double a, double h) {
  const int kmax = static_cast<int>(std::ceil(2.0 * h / a)) + 1;
  double s = 0.0;
  for (int l = -kmax; l <= kmax; ++l)
    for (int k = -kmax; k <= kmax; ++k) s += a * a * cubic_w(a * std::hypot(k, l), h);
  return s;
}

const cs::mat::MaterialModel& elastic_al() {
  static const cs::mat::MaterialModel model = [] {
    cs::mat::ModelOptions mo;
    mo.plasticity = false;
    return cs::mat::MaterialModel(cs::mat::find_material("aluminium-seed"), mo);
  }();
  return model;
}
double rho0() { return elastic_al().params().rho0; }

constexpr double kDx = 1e-6;
const DomainBox kBox{-1e-3, 1e-3, -1e-3, 1e-3};

using VelocityField = std::function<std::array<double, 2>(double, double)>;

// n × n square lattice of pitch `pitch` centred on the origin (particle (i, j)
// has index j n + i); masses ρ0 kDx² (the system's spacing is kDx whatever the pitch).
void add_block(ParticleSystem& s, int n, double pitch, const VelocityField& v,
               double x_offset = 0.0) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * pitch + x_offset, y = (j - 0.5 * (n - 1)) * pitch;
      const auto u = v(x, y);
      s.add_particle(x, y, u[0], u[1]);
    }
}

ParticleSystem block(int n, double pitch, const VelocityField& v) {
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  add_block(s, n, pitch, v);
  return s;
}

const VelocityField at_rest = [](double, double) { return std::array<double, 2>{0.0, 0.0}; };

// Particles at least `depth` lattice rows from every edge of an n × n block.
std::vector<std::size_t> interior(int n, int depth) {
  std::vector<std::size_t> out;
  for (int j = depth; j < n - depth; ++j)
    for (int i = depth; i < n - depth; ++i) out.push_back(static_cast<std::size_t>(j * n + i));
  return out;
}

// Σ_j m_j W_ij over particles [begin, end) (the own-body summation density, self included).
double brute_force_density(const ParticleData& p, std::size_t i, std::size_t begin,
                           std::size_t end, double h) {
  double rho = 0.0;
  for (std::size_t j = begin; j < end; ++j)
    rho += p.mass[j] * cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
  return rho;
}

// ---------------------------------------------------------------------------
// Summation density
// ---------------------------------------------------------------------------

// A 20 × 20 block at rest next to a second body (4 × 20, touching: same pitch
// across the interface). With density = summation the constructor's zero-length
// step sets ρ_i = Σ_{j ∈ own body} m_j W_ij. Asserted:
//  * every particle of the first body: equal to the brute-force own-body sum
//    (1e-12 relative: round-off of a ~20-term sum in a different order);
//  * the particles next to the other body do NOT see it (own-body sum, ≥ 10 %
//    below the sum over both bodies, which they would get if the lists crossed bodies);
//  * interior particles (≥ 3 rows in, full support 2h = 2.6 dx): ρ0 times the
//    lattice sum Σ dx² W(|k| dx) = 0.999947 at h/dx = 1.3, which is within 1e-4
//    of 1 (the cubic spline's lattice-sum error at this h/dx; computed here);
//  * density = continuity leaves ρ = ρ0 exactly: 5.3e-5 away from the summation
//    value, far outside the 1e-12 tolerance, so ignoring the switch fails.
TEST(SphSummationDensity, OwnBodyLatticeSum) {
  const int n = 20;
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  add_block(s, n, kDx, at_rest);
  s.add_body("neighbour", elastic_al(), 300.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 4; ++i)
      s.add_particle((0.5 * (n + 1) + i) * kDx, (j - 0.5 * (n - 1)) * kDx, 0.0, 0.0);
  ParticleSystem s_cont = s;

  SphOptions o;
  o.density = DensityMode::summation;
  const Solver solver(std::move(s), o, ContactSetup{}, kBox);
  const auto& p = solver.system().particles;
  const double h = solver.smoothing_length();
  ASSERT_DOUBLE_EQ(h, 1.3 * kDx);
  const std::size_t nb = static_cast<std::size_t>(n * n);

  double max_err = 0.0, min_cross_deficit = 1.0;
  for (std::size_t i = 0; i < nb; ++i) {
    const double own = brute_force_density(p, i, 0, nb, h);
    max_err = std::max(max_err, std::abs(p.rho[i] - own) / own);
    if (i % static_cast<std::size_t>(n) == static_cast<std::size_t>(n - 1)) {  // next to body 2
      const double both = brute_force_density(p, i, 0, p.size(), h);
      min_cross_deficit = std::min(min_cross_deficit, 1.0 - p.rho[i] / both);
    }
  }
  const double sum = lattice_sum(kDx, h);
  double max_interior_err = 0.0;
  for (std::size_t i : interior(n, 3))
    max_interior_err = std::max(max_interior_err, std::abs(p.rho[i] / rho0() - sum));
  const std::size_t corner = 0;
  std::cout << "lattice sum " << sum << "; interior rho/rho0 − sum " << max_interior_err
            << "; own-body error " << max_err << "; corner rho/rho0 " << p.rho[corner] / rho0()
            << "; edge next to body 2: own-body sum " << min_cross_deficit
            << " below the two-body sum\n";
  EXPECT_LT(max_err, 1e-12);
  EXPECT_LT(max_interior_err, 1e-12);
  EXPECT_NEAR(sum, 1.0, 1e-4);
  EXPECT_GT(min_cross_deficit, 0.1);
  // Free-surface deficiency (README): the corner particle, dx/2 inside both
  // faces, keeps the own-body sum 0.58 ρ0 (brute force above), between the
  // quarter and the three quarters of the kernel that bound it.
  EXPECT_GT(p.rho[corner] / rho0(), 0.25);
  EXPECT_LT(p.rho[corner] / rho0(), 0.75);

  // Continuity: ρ = ρ0 exp(0) = ρ0 exactly at construction, for every particle.
  const Solver cont(std::move(s_cont), SphOptions{}, ContactSetup{}, kBox);
  for (std::size_t i = 0; i < nb; ++i) ASSERT_EQ(cont.system().particles.rho[i], rho0()) << i;
  ASSERT_GT(std::abs(sum - 1.0), 1e3 * 1e-12);  // the two modes are distinguishable
}

// Unequal masses (areas 0.7–1.3 dx² on the lattice): ρ_i = Σ_j m_j W_ij weights
// each neighbour by its own mass. Asserted against the brute-force sum to 1e-12
// at every particle; a sum with m_i for m_j (indistinguishable with equal
// masses, as in the tests above) is checked to be > 1 % off somewhere.
TEST(SphSummationDensity, WeightsNeighbourMasses) {
  const int n = 10;
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s.add_particle(i * kDx, j * kDx, 0.0, 0.0, Constraint::free,
                     kDx * kDx * (1.0 + 0.3 * std::sin(1.9 * i + 0.7 * j)));
  SphOptions o;
  o.density = DensityMode::summation;
  const Solver solver(std::move(s), o, ContactSetup{}, kBox);
  const auto& p = solver.system().particles;
  const double h = solver.smoothing_length();
  double max_err = 0.0, max_variant = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double own = brute_force_density(p, i, 0, p.size(), h);
    double variant = 0.0;  // Σ_j m_i W_ij
    for (std::size_t j = 0; j < p.size(); ++j)
      variant += p.mass[i] * cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
    max_err = std::max(max_err, std::abs(p.rho[i] - own) / own);
    max_variant = std::max(max_variant, std::abs(variant - own) / own);
  }
  std::cout << "unequal masses: summation density vs brute force " << max_err
            << "; the m_i variant differs by up to " << max_variant << "\n";
  EXPECT_LT(max_err, 1e-12);
  EXPECT_GT(max_variant, 0.01);
}

// A lattice compressed (or stretched) uniformly by s in both directions,
// masses kept at ρ0 dx²: ρ = ρ0/s² times the lattice sum at pitch s dx,
// S(s) = Σ (s dx)² W(|k| s dx): 1.00289 at s = 0.9, 1.00137 at 0.95, 0.99944 at
// 1.05. Asserted at interior particles after construction and after one step
// (fixed Δt = 1e-13 s): ρ = ρ0 S(s)/s² to 1e-12, and ρ s²/ρ0 within 1 % of 1
// (lattice-sum accuracy, 0.29 % at s = 0.9). Ignoring s (continuity, or a fixed
// ρ0) is 9–23 % off. At construction "interior" is ≥ 2 rows in (full support);
// after the step ≥ 6 rows in, where every neighbour's acceleration vanishes by
// symmetry (the free edges, under a pressure of ~20 GPa at s = 0.9,
// accelerate at ~1e13 m/s² and move their neighbours' rows by ~1e-8 dx), and
// every particle is also checked against the brute-force sum at its position.
TEST(SphSummationDensity, UniformCompressionGivesInverseSquareOfStretch) {
  const int n = 16;
  for (double s : {0.9, 0.95, 1.05}) {
    SphOptions o;
    o.density = DensityMode::summation;
    o.fixed_time_step = 1e-13;
    Solver solver(block(n, s * kDx, at_rest), o, ContactSetup{}, kBox);
    const double h = solver.smoothing_length();
    const double expected = rho0() * lattice_sum(s * kDx, h) / (s * s);
    for (int stage = 0; stage < 2; ++stage) {
      if (stage == 1) {
        ASSERT_TRUE(solver.step()) << solver.failure();
      }
      const auto& p = solver.system().particles;
      double max_err = 0.0, max_dev = 0.0, max_brute = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double brute = brute_force_density(p, i, 0, p.size(), solver.smoothing_length());
        max_brute = std::max(max_brute, std::abs(p.rho[i] - brute) / brute);
      }
      for (std::size_t i : interior(n, stage == 0 ? 2 : 6)) {
        max_err = std::max(max_err, std::abs(p.rho[i] - expected) / expected);
        max_dev = std::max(max_dev, std::abs(p.rho[i] * s * s / rho0() - 1.0));
      }
      std::cout << "s = " << s << (stage ? " after one step" : " at construction")
                << ": rho s^2/rho0 − 1 up to " << max_dev << ", vs lattice sum " << max_err
                << ", vs brute-force sum " << max_brute << "\n";
      EXPECT_LT(max_brute, 1e-12);
      EXPECT_LT(max_err, 1e-12);
      EXPECT_LT(max_dev, 0.01);
    }
  }
}

// A small uniform compression v = −ε̇ x for one step of Δt (strain e = ε̇ Δt):
//  * continuity (kernel correction on, exact for a linear field): the drift
//    scales the lattice by 1 − e, L = −ε̇/(1 − e) I, so ρ/ρ0 = exp(2e/(1 − e))
//    to round-off (1e-12);
//  * summation: ρ(Δt)/ρ(0) = S(1 − e)/(S(1)(1 − e)²) exactly (1e-12), with S the
//    lattice sum above;
//  * the two relative density changes agree to 2 % of 2e: they differ by
//    e d ln S/d ln(h/dx) ≈ 0.021 e at h/dx = 1.3 (summation keeps h fixed while
//    the lattice shrinks) plus e² (exp(2e/(1−e)) vs (1−e)⁻²). So the agreement
//    is first order with a 1 % lattice term, not O(e²) as one might hope.
// Interior = ≥ 6 rows in: there every neighbour's acceleration is zero by symmetry.
TEST(SphSummationDensity, AgreesWithContinuityForSmallCompression) {
  const int n = 24;
  const double dt = 1e-11;
  for (double e : {1e-3, 4e-3}) {
    const double rate = e / dt;
    const VelocityField v = [rate](double x, double y) {
      return std::array<double, 2>{-rate * x, -rate * y};
    };
    SphOptions oc, os;
    oc.fixed_time_step = os.fixed_time_step = dt;
    os.density = DensityMode::summation;
    Solver cont(block(n, kDx, v), oc, ContactSetup{}, kBox);
    Solver summ(block(n, kDx, v), os, ContactSetup{}, kBox);
    const std::vector<double> rho_s0 = summ.system().particles.rho;
    ASSERT_TRUE(cont.step()) << cont.failure();
    ASSERT_TRUE(summ.step()) << summ.failure();
    const double h = summ.smoothing_length();
    const double s1 = lattice_sum(kDx, h), s2 = lattice_sum((1.0 - e) * kDx, h);
    const double cont_expected = std::exp(2.0 * e / (1.0 - e));
    const double summ_expected = s2 / (s1 * (1.0 - e) * (1.0 - e));
    double err_c = 0.0, err_s = 0.0, max_diff = 0.0;
    const auto& pc = cont.system().particles;
    const auto& ps = summ.system().particles;
    for (std::size_t i : interior(n, 6)) {
      const double rc = pc.rho[i] / rho0(), rs = ps.rho[i] / rho_s0[i];
      err_c = std::max(err_c, std::abs(rc - cont_expected));
      err_s = std::max(err_s, std::abs(rs - summ_expected));
      max_diff = std::max(max_diff, std::abs((rs - 1.0) - (rc - 1.0)));
      ASSERT_NEAR(rho_s0[i], rho0() * s1, 1e-12 * rho0());
    }
    std::cout << "e = " << e << ": continuity drho/rho " << cont_expected - 1.0 << " (err "
              << err_c << "), summation " << summ_expected - 1.0 << " (err " << err_s
              << "), difference " << max_diff << " = " << max_diff / e << " e\n";
    EXPECT_LT(err_c, 1e-12);
    EXPECT_LT(err_s, 1e-12);
    EXPECT_LT(max_diff, 0.02 * 2.0 * e);
    // A summation that used the old positions would give no change at all: 2e off.
    ASSERT_GT(2.0 * e, 100.0 * 1e-12);
  }
}

// ---------------------------------------------------------------------------
// XSPH
// ---------------------------------------------------------------------------

// A block translating rigidly: v_j − v_i = 0 exactly, so the XSPH term is
// exactly zero and 20 steps with ε = 0.5 give bitwise the positions of ε = 0;
// each particle moved t v (to 1e-12 of the displacement: round-off of 20
// additions). A form without the (v_j − v_i) difference, ε Σ (m_j/ρ̄) W v_j,
// would move it by (1 + ε·0.99995) t v: 50 % off.
TEST(SphXsph, RigidTranslationUnchanged) {
  const int n = 12;
  const double vx = 300.0, vy = -200.0;
  const VelocityField v = [=](double, double) { return std::array<double, 2>{vx, vy}; };
  SphOptions on, off;
  on.xsph_epsilon = 0.5;
  Solver a(block(n, kDx, v), on, ContactSetup{}, kBox);
  Solver b(block(n, kDx, v), off, ContactSetup{}, kBox);
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(a.step()) << a.failure();
    ASSERT_TRUE(b.step()) << b.failure();
  }
  const auto& pa = a.system().particles;
  const auto& pb = b.system().particles;
  const double t = a.time(), disp = t * std::hypot(vx, vy);
  double max_err = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.x[i], pb.x[i]) << i;
    ASSERT_EQ(pa.y[i], pb.y[i]) << i;
    ASSERT_EQ(pa.vx[i], vx);
    ASSERT_EQ(pa.vy[i], vy);
    max_err = std::max(max_err, std::hypot(pa.x[i] - pa.x0[i] - vx * t, pa.y[i] - pa.y0[i] - vy * t));
  }
  std::cout << "rigid translation with XSPH: displacement " << disp << " m, error " << max_err
            << " m\n";
  EXPECT_LT(max_err, 1e-12 * disp);
}

// Three particles of unequal mass (areas 1, 0.8, 1.3 dx²) and density (ρ0 ×
// 1, 1.02, 0.97), all pairs within 2h, artificial viscosity and stress off,
// ε = 0.5, fixed Δt = 1e-10 s. By hand (Monaghan 1989, as in solver.hpp):
//   v½_i = v_i + ½Δt a_i  (a_i: the constructor's accelerations, from the pressures)
//   Δx_i = Δt (v½_i + ε Σ_j m_j/(½(ρ_i + ρ_j)) W_ij (v½_j − v½_i))
// Asserted: the solver's displacement equals it to 1e-9 of the XSPH part
// (round-off of x¹ − x⁰ with |x| ~ 1e-6 m: ~1e-22 m vs an XSPH part ~1e-10 m);
// the XSPH part is the difference to the same step with ε = 0; velocities
// carry no XSPH term: v¹ = v½ + ½Δt a¹ bitwise. The variants m_i for m_j, ρ_i
// for ρ̄_ij, and ε = 0 are each checked to lie > 1000 tolerances away.
TEST(SphXsph, ThreeParticleCorrectionByHand) {
  const double eps = 0.5, dt = 1e-10;
  const std::array<double, 3> x{0.0, 1.1 * kDx, 0.4 * kDx}, y{0.0, 0.3 * kDx, 1.5 * kDx};
  const std::array<double, 3> vx{10.0, -5.0, 3.0}, vy{0.0, 20.0, -7.0};
  const std::array<double, 3> area{1.0, 0.8, 1.3}, dens{1.0, 1.02, 0.97};
  const auto make = [&] {
    ParticleSystem s(kDx);
    s.add_body("three", elastic_al(), 300.0);
    for (int i = 0; i < 3; ++i) s.add_particle(x[i], y[i], vx[i], vy[i], Constraint::free, area[i] * kDx * kDx);
    for (int i = 0; i < 3; ++i) s.particles.rho[i] = dens[i] * rho0();
    return s;
  };
  SphOptions o;
  o.artificial_viscosity = false;
  o.artificial_stress = false;
  o.fixed_time_step = dt;
  SphOptions o_off = o;
  o.xsph_epsilon = eps;
  Solver s(make(), o, ContactSetup{}, kBox);
  Solver s_off(make(), o_off, ContactSetup{}, kBox);
  const ParticleData p0 = s.system().particles;  // after the constructor: ρ, a⁰
  const double h = s.smoothing_length();

  std::array<double, 3> vhx{}, vhy{};
  const double half = 0.5 * dt;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(p0.rho[i], dens[i] * rho0());
    vhx[i] = p0.vx[i] + half * p0.ax[i];
    vhy[i] = p0.vy[i] + half * p0.ay[i];
  }
  // XSPH velocity with weights m_j/ρ̄ (expected) and two wrong variants.
  const auto xsph = [&](int i, int variant) {
    std::array<double, 2> c{0.0, 0.0};
    for (int j = 0; j < 3; ++j) {
      if (j == i) continue;
      const double r = std::hypot(p0.x[i] - p0.x[j], p0.y[i] - p0.y[j]);
      EXPECT_LT(r, 2.0 * h);
      const double m = variant == 1 ? p0.mass[i] : p0.mass[j];
      const double rho = variant == 2 ? p0.rho[i] : 0.5 * (p0.rho[i] + p0.rho[j]);
      const double w = m / rho * cubic_w(r, h);
      c[0] += eps * w * (vhx[j] - vhx[i]);
      c[1] += eps * w * (vhy[j] - vhy[i]);
    }
    return c;
  };
  ASSERT_TRUE(s.step()) << s.failure();
  ASSERT_TRUE(s_off.step()) << s_off.failure();
  const auto& p = s.system().particles;
  const auto& q = s_off.system().particles;
  for (int i = 0; i < 3; ++i) {
    const auto c = xsph(i, 0), c_m = xsph(i, 1), c_rho = xsph(i, 2);
    const double tol = 1e-9 * dt * std::hypot(c[0], c[1]);
    const double dx = p.x[i] - p0.x[i], dy = p.y[i] - p0.y[i];
    std::cout << "particle " << i << ": XSPH velocity (" << c[0] << ", " << c[1]
              << ") m/s; solver (" << (dx / dt - vhx[i]) << ", " << (dy / dt - vhy[i])
              << ") m/s\n";
    EXPECT_NEAR(dx, dt * (vhx[i] + c[0]), tol);
    EXPECT_NEAR(dy, dt * (vhy[i] + c[1]), tol);
    // The XSPH part is what separates ε = 0.5 from ε = 0 (same v½: a⁰ does not depend on ε).
    EXPECT_NEAR(p.x[i] - q.x[i], dt * c[0], tol);
    EXPECT_NEAR(p.y[i] - q.y[i], dt * c[1], tol);
    // The assertions bite: wrong masses, wrong density or no XSPH are far off.
    EXPECT_GT(dt * std::hypot(c_m[0] - c[0], c_m[1] - c[1]), 1e3 * tol);
    EXPECT_GT(dt * std::hypot(c_rho[0] - c[0], c_rho[1] - c[1]), 1e3 * tol);
    EXPECT_GT(dt * std::hypot(c[0], c[1]), 1e3 * tol);
    // XSPH moves positions only: the closing kick starts from v½ (to 4 ulps:
    // the solver may fuse the multiply-add, -march=native).
    EXPECT_DOUBLE_EQ(p.vx[i], vhx[i] + half * p.ax[i]);
    EXPECT_DOUBLE_EQ(p.vy[i], vhy[i] + half * p.ay[i]);
  }
}

// XSPH's correction is antisymmetric under m_i × (weight m_j/ρ̄_ij W_ij,
// symmetric), so Σ_i m_i δv_i = 0: it changes no velocity and moves the centre
// of mass by exactly t P/M, P the (conserved) momentum. A 12 × 12 block with
// masses varying ±20 %, densities ±1 % and a sheared, perturbed velocity field,
// all default terms on (viscosity, artificial stress), ε = 0.5, 30 CFL steps.
// Asserted: momentum drift < 1e-12 of Σ m|v|, centre-of-mass displacement
// equal to t P/M within 1e-9 of the mean XSPH displacement of a particle (measured
// against an ε = 0 run, which must be > 1e-3 dx away, so XSPH acted). A weight with
// ρ_j in place of ρ̄_ij (not symmetric) would shift the centre of mass in the
// first step alone by more than 1000× that tolerance (computed below).
TEST(SphXsph, MomentumAndCentreOfMassUnaffected) {
  const int n = 12;
  const double eps = 0.5;
  const auto make = [&] {
    ParticleSystem s(kDx);
    s.add_body("block", elastic_al(), 300.0);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i - 0.5 * (n - 1)) * kDx, y = (j - 0.5 * (n - 1)) * kDx;
        const double vx = 2e7 * y + 30.0 * std::sin(1.7 * i + 0.9 * j);
        const double vy = 20.0 + 10.0 * std::cos(0.7 * i - 1.3 * j);
        s.add_particle(x, y, vx, vy, Constraint::free,
                       kDx * kDx * (1.0 + 0.2 * std::sin(2.3 * i + 1.1 * j)));
      }
    for (std::size_t k = 0; k < s.size(); ++k)
      s.particles.rho[k] = rho0() * (1.0 + 0.01 * std::cos(0.37 * static_cast<double>(k)));
    return s;
  };
  SphOptions on, off;
  on.xsph_epsilon = eps;
  Solver a(make(), on, ContactSetup{}, kBox);
  Solver b(make(), off, ContactSetup{}, kBox);
  const auto& p = a.system().particles;
  double mass = 0.0, mv = 0.0, cx0 = 0.0, cy0 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    mv += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
    cx0 += p.mass[i] * p.x[i];
    cy0 += p.mass[i] * p.y[i];
  }
  cx0 /= mass;
  cy0 /= mass;
  const auto P0 = a.momentum();

  // First-step centre-of-mass shift of the non-symmetric variant (weights m_j/ρ_j).
  const double h = a.smoothing_length(), dt0 = a.dt();
  double shift_x = 0.0, shift_y = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      const double w = cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
      if (i == j || w == 0.0) continue;
      const double vhx_i = p.vx[i] + 0.5 * dt0 * p.ax[i], vhx_j = p.vx[j] + 0.5 * dt0 * p.ax[j];
      const double vhy_i = p.vy[i] + 0.5 * dt0 * p.ay[i], vhy_j = p.vy[j] + 0.5 * dt0 * p.ay[j];
      const double c = p.mass[i] * eps * p.mass[j] / p.rho[j] * w;
      shift_x += dt0 * c * (vhx_j - vhx_i) / mass;
      shift_y += dt0 * c * (vhy_j - vhy_i) / mass;
    }

  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(a.step()) << a.failure();
    ASSERT_TRUE(b.step()) << b.failure();
  }
  double cx = 0.0, cy = 0.0, xsph_disp = 0.0;
  const auto& q = b.system().particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    cx += p.mass[i] * p.x[i];
    cy += p.mass[i] * p.y[i];
    xsph_disp += std::hypot(p.x[i] - q.x[i], p.y[i] - q.y[i]) / static_cast<double>(p.size());
  }
  cx /= mass;
  cy /= mass;
  const auto P = a.momentum();
  const double t = a.time();
  const double com_err = std::hypot(cx - cx0 - t * P0[0] / mass, cy - cy0 - t * P0[1] / mass);
  const double tol = 1e-9 * xsph_disp;
  std::cout << "XSPH block: momentum drift " << std::hypot(P[0] - P0[0], P[1] - P0[1]) / mv
            << " of sum m|v|; mean XSPH displacement " << xsph_disp << " m; centre-of-mass error "
            << com_err << " m; rho_j-weight variant would shift it by "
            << std::hypot(shift_x, shift_y) << " m in step 1\n";
  EXPECT_LT(std::hypot(P[0] - P0[0], P[1] - P0[1]), 1e-12 * mv);
  EXPECT_GT(xsph_disp, 1e-3 * kDx);
  EXPECT_LT(com_err, tol);
  EXPECT_GT(std::hypot(shift_x, shift_y), 1e3 * tol);
}

// ---------------------------------------------------------------------------
// Balsara switch
// ---------------------------------------------------------------------------

// The switch value itself is private; its effect is not: the artificial-
// viscosity heating of a particle is linear in ½(f_i + f_j), so for a linear
// velocity field v = A x (uniform f) the heating of an interior particle with
// the switch on over that with it off is f. One step of Δt = 1e-12 s; the
// velocity gradient the solver sees at step 1 is L = A (I + Δt A)⁻¹ (the drift
// maps x⁰ to (I + Δt A) x⁰ and the kernel-corrected gradient is exact for a
// linear field), and the guard uses the constructor's sound speed c (read back).
// Interior = ≥ 6 rows in (neighbours' accelerations vanish by symmetry).
// Artificial stress is off: viscous_work also holds its work, which is not
// scaled by f (it would be in simple shear, whose principal stress is tensile).
// Would fail if: the guard were left out (slow compression → 1 instead of
// 0.286), the curl were |∂vy/∂x + ∂vx/∂y| or missing (rotation case → 1 instead
// of 1/3), the divergence were not of the corrected gradient, or Π were not scaled.
struct BalsaraCase {
  const char* name;
  std::array<double, 4> a;  // A = [[a0, a1], [a2, a3]] [1/s]
};

double balsara_expected(const std::array<double, 4>& A, double dt, double c, double h) {
  // L = A (I + dt A)⁻¹
  const double m00 = 1.0 + dt * A[0], m01 = dt * A[1], m10 = dt * A[2], m11 = 1.0 + dt * A[3];
  const double det = m00 * m11 - m01 * m10;
  const double i00 = m11 / det, i01 = -m01 / det, i10 = -m10 / det, i11 = m00 / det;
  const double l00 = A[0] * i00 + A[1] * i10, l01 = A[0] * i01 + A[1] * i11;
  const double l10 = A[2] * i00 + A[3] * i10, l11 = A[2] * i01 + A[3] * i11;
  const double div = std::abs(l00 + l11), curl = std::abs(l10 - l01);
  return div / (div + curl + 1e-4 * c / h);
}

TEST(SphBalsara, HeatingRatioEqualsSwitchValue) {
  const int n = 20;
  const double dt = 1e-12;
  // 10⁻⁴ c/h = 1e-4 × 6503 m/s / 1.3 µm = 5.0e5 1/s sets the scale of the guard.
  const BalsaraCase cases[] = {
      {"uniform compression 1e8/s", {-1e8, 0.0, 0.0, -1e8}},        // f = 2e8/(2e8 + 5e5) = 0.9975
      {"slow compression 1e5/s", {-1e5, 0.0, 0.0, -1e5}},           // f = 2e5/(2e5 + 5e5) = 0.29
      {"compression 1e8/s + rotation 2e8/s", {-0.5e8, -1e8, 1e8, -0.5e8}},  // f = 1/3
      {"simple shear 1e8/s", {0.0, 1e8, 0.0, 0.0}},                 // div = 0: f = 0
      // pure shear: curl = 0 and div = −2γ²Δt/(1 − γ²Δt²) = −2e4/s after the drift:
      // f = 2e4/(2e4 + 5e5) = 0.038 (the guard, not the curl, suppresses it)
      {"pure shear 1e8/s", {0.0, 1e8, 1e8, 0.0}},
  };
  for (const auto& bc : cases) {
    const auto A = bc.a;
    const VelocityField v = [A](double x, double y) {
      return std::array<double, 2>{A[0] * x + A[1] * y, A[2] * x + A[3] * y};
    };
    SphOptions on, off;
    on.fixed_time_step = off.fixed_time_step = dt;
    on.artificial_stress = off.artificial_stress = false;
    on.av_balsara = true;
    Solver s_on(block(n, kDx, v), on, ContactSetup{}, kBox);
    Solver s_off(block(n, kDx, v), off, ContactSetup{}, kBox);
    const auto c0 = s_on.system().particles.sound_speed;
    ASSERT_TRUE(s_on.step()) << s_on.failure();
    ASSERT_TRUE(s_off.step()) << s_off.failure();
    const auto& pn = s_on.system().particles;
    const auto& pf = s_off.system().particles;
    double max_err = 0.0, f_seen = 0.0, f_exp = 0.0, min_off = 1e300;
    for (std::size_t i : interior(n, 6)) {
      f_exp = balsara_expected(A, dt, c0[i], s_on.smoothing_length());
      f_seen = pn.viscous_work[i] / pf.viscous_work[i];
      max_err = std::max(max_err, std::abs(f_seen - f_exp));
      min_off = std::min(min_off, pf.viscous_work[i]);
    }
    std::cout << bc.name << ": heating ratio on/off " << f_seen << ", Balsara f " << f_exp
              << " (max |difference| " << max_err << ")\n";
    EXPECT_GT(min_off, 0.0);  // the viscosity acts without the switch
    EXPECT_LT(max_err, 1e-9);
  }
}

// The analytic limits of the same construction, stated as the brief's bounds:
// in compression the switch keeps the viscosity (f > 0.99 at 1e8/s), in simple
// shear (a rotation plus a pure shear) it removes it (f < 1e-2; measured ~1e-16).
// A rigid rotation is not tested: v_ij · r_ij = 0 for every pair, so Monaghan's
// Π vanishes with or without the switch and f cannot be observed.
TEST(SphBalsara, CompressionKeepsAndShearRemovesViscosity) {
  const int n = 20;
  const double dt = 1e-12;
  const auto ratio = [&](const std::array<double, 4>& A) {
    const VelocityField v = [A](double x, double y) {
      return std::array<double, 2>{A[0] * x + A[1] * y, A[2] * x + A[3] * y};
    };
    SphOptions on, off;
    on.fixed_time_step = off.fixed_time_step = dt;
    on.artificial_stress = off.artificial_stress = false;
    on.av_balsara = true;
    Solver s_on(block(n, kDx, v), on, ContactSetup{}, kBox);
    Solver s_off(block(n, kDx, v), off, ContactSetup{}, kBox);
    EXPECT_TRUE(s_on.step() && s_off.step());
    double lo = 1e300, hi = 0.0;
    for (std::size_t i : interior(n, 6)) {
      const double r = s_on.system().particles.viscous_work[i] /
                       s_off.system().particles.viscous_work[i];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    return std::array<double, 2>{lo, hi};
  };
  const auto comp = ratio({-1e8, 0.0, 0.0, -1e8});
  const auto shear = ratio({0.0, 1e8, 0.0, 0.0});
  std::cout << "compression: on/off " << comp[0] << "–" << comp[1] << "; simple shear: "
            << shear[0] << "–" << shear[1] << "\n";
  EXPECT_GT(comp[0], 0.99);
  EXPECT_LE(comp[1], 1.0);
  EXPECT_LT(shear[1], 1e-2);
  EXPECT_GE(shear[0], 0.0);
}

// (dW/dr)/r of the cubic spline, written out independently.
double cubic_f(double r, double h) {
  const double q = r / h, scale = 10.0 / (7.0 * M_PI * h * h) / (h * h);
  if (q < 1.0) return scale * (-3.0 + 2.25 * q);
  if (q < 2.0) return -scale * 0.75 * (2.0 - q) * (2.0 - q) / q;
  return 0.0;
}

// Two approaching particles of unequal mass and density: the switch values of
// the two differ, so this checks the pair average ½(f_i + f_j) that the uniform
// fields above cannot see. With two particles M_i = −(m_j/ρ_i) r ⊗ ∇W is rank
// one, det = 0 < 0.1, so B = I and L_i = (m_j/ρ_i) F (v_j − v_i) ⊗ r_ij
// (F = (dW/dr)/r, r_ij = x_i − x_j at the drifted positions, v at the half
// step, ρ_i the density before the step). By hand, one step of Δt = 1e-12 s,
// artificial stress off (Monaghan 1992 Eq. 4.1–4.2, Balsara 1995):
//   f_i = |tr L_i| / (|tr L_i| + |L_i,yx − L_i,xy| + 1e-4 c_i/h)   (c_i: constructor's)
//   μ = h v_ij·r_ij/(r² + η²h²),  Π = ½(f_i + f_j)(−α c̄ μ + β μ²)/ρ̄   (c̄, ρ̄ after the update)
//   viscous work_i = m_i Δt · ½ m_j Π F v_ij·r_ij
// Asserted to 1e-10 relative, with the switch on and off (f̄ = 1). Rates of the
// order of the guard 1e-4 c/h make f_i/f_j = 0.58/0.75 here; f_i alone in place
// of the average is checked to be > 1000 tolerances away.
TEST(SphBalsara, TwoParticleHeatingByHand) {
  const double dt = 1e-12, area_i = 0.6, area_j = 1.0, dens_i = 1.0, dens_j = 1.01;
  for (bool balsara : {true, false}) {
    ParticleSystem s(kDx);
    s.add_body("pair", elastic_al(), 300.0);
    s.add_particle(0.0, 0.0, 2.0, 1.5, Constraint::free, area_i * kDx * kDx);
    s.add_particle(1.1 * kDx, 0.4 * kDx, -1.0, -0.5, Constraint::free, area_j * kDx * kDx);
    s.particles.rho[0] = dens_i * rho0();
    s.particles.rho[1] = dens_j * rho0();
    SphOptions o;
    o.fixed_time_step = dt;
    o.artificial_stress = false;
    o.av_balsara = balsara;
    Solver solver(std::move(s), o, ContactSetup{}, kBox);
    const ParticleData p0 = solver.system().particles;
    const double h = solver.smoothing_length();
    ASSERT_TRUE(solver.step()) << solver.failure();
    const auto& p1 = solver.system().particles;
    const double half = 0.5 * dt;
    const double vxi = p0.vx[0] + half * p0.ax[0], vyi = p0.vy[0] + half * p0.ay[0];
    const double vxj = p0.vx[1] + half * p0.ax[1], vyj = p0.vy[1] + half * p0.ay[1];
    const double rx = p1.x[0] - p1.x[1], ry = p1.y[0] - p1.y[1], r = std::hypot(rx, ry);
    const double F = cubic_f(r, h);
    const double dvx = vxj - vxi, dvy = vyj - vyi;  // v_j − v_i
    const auto f_of = [&](double k, double c) {
      const double div = std::abs(k * F * (dvx * rx + dvy * ry));
      const double curl = std::abs(k * F * (dvy * rx - dvx * ry));
      return div / (div + curl + 1e-4 * c / h);
    };
    const double fi = balsara ? f_of(p0.mass[1] / p0.rho[0], p0.sound_speed[0]) : 1.0;
    const double fj = balsara ? f_of(p0.mass[0] / p0.rho[1], p0.sound_speed[1]) : 1.0;
    const double vr = -(dvx * rx + dvy * ry);  // v_ij · r_ij
    ASSERT_LT(vr, 0.0);
    const double mu = h * vr / (r * r + 0.01 * h * h);
    const double c_bar = 0.5 * (p1.sound_speed[0] + p1.sound_speed[1]);
    const double rho_bar = 0.5 * (p1.rho[0] + p1.rho[1]);
    const double pi0 = (-1.0 * c_bar * mu + 2.0 * mu * mu) / rho_bar;  // α = 1, β = 2
    const double base = 0.5 * F * vr * dt * p0.mass[0] * p0.mass[1] * pi0;  // m_i m_j Δt ½ Π₀ F vr
    const double expected_i = 0.5 * (fi + fj) * base, expected_j = expected_i;
    std::cout << "two particles, Balsara " << (balsara ? "on" : "off") << ": f_i " << fi
              << ", f_j " << fj << "; viscous work " << p1.viscous_work[0] << ", "
              << p1.viscous_work[1] << " J/m, by hand " << expected_i << "\n";
    EXPECT_NEAR(p1.viscous_work[0], expected_i, 1e-10 * expected_i);
    EXPECT_NEAR(p1.viscous_work[1], expected_j, 1e-10 * expected_j);
    if (balsara) {
      EXPECT_GT(std::abs(fi * base - expected_i), 1e3 * 1e-10 * expected_i);
      EXPECT_GT(std::abs(fj * base - expected_j), 1e3 * 1e-10 * expected_j);
    }
  }
}

// An impact-like flow: the seed case (780 m/s; substrate 3 D × 1.5 D) at
// resolution 8 for the first 12 ns (contact from 0.3 ns). 0 ≤ f ≤ 1, so in the
// same flow the switch can only lower the viscous heating; the two flows
// diverge, so this is a plausibility bound, not an identity: asserted
// on < 0.95 off (measured 0.77: the jetting, shear-dominated flow at the
// contact edge loses a quarter of its viscous heating; a switch that does
// nothing gives exactly 1) and on > 0.5 off (the compressive front keeps its
// viscosity, f ≈ 1 there). Viscous work here includes the artificial stress.
TEST(SphBalsara, ImpactViscousHeatingNotIncreased) {
  auto c = cs::deck::load_case(std::filesystem::path(CS_SOURCE_DIR) /
                               "benchmarks/cases/al_on_al_seed.toml");
  c.substrate.width = 3.0 * c.particle.diameter;
  c.substrate.depth = 1.5 * c.particle.diameter;
  double heat[2] = {0.0, 0.0}, e0 = 0.0;
  for (int k = 0; k < 2; ++k) {
    SphOptions o;
    o.av_balsara = k == 1;
    auto setup = build_impact(c, o, 780.0, 8, false);
    Solver s(std::move(setup.system), o, setup.contact, setup.domain);
    e0 = s.energy().kinetic;
    while (s.time() < 12e-9) ASSERT_TRUE(s.step()) << s.failure();
    heat[k] = s.energy().viscous;
  }
  std::cout << "impact: viscous heating off " << heat[0] / e0 << ", on " << heat[1] / e0
            << " of the impact energy (on/off " << heat[1] / heat[0] << ")\n";
  EXPECT_GT(heat[0], 0.0);
  EXPECT_LT(heat[1], 0.95 * heat[0]);
  EXPECT_GT(heat[1], 0.5 * heat[0]);
}

}  // namespace
