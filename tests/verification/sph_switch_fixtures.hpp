// Shared fixtures of the SPH formulation-switch tests
// (sph_summation_density_test.cpp, sph_xsph_test.cpp, sph_balsara_test.cpp):
// an independently written cubic spline, a lattice builder and an elastic
// aluminium, so that a wrong constant in the solver shows as well.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/mat/material_library.hpp"
#include "cs/sph/impact_setup.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <vector>

namespace cs_sph_switch_test {

using namespace cs::sph;

// Cubic B-spline in 2D, written out independently: 10/(7πh²){1 − 3/2q² + 3/4q³; ¼(2 − q)³; 0}.
inline double cubic_w(double r, double h) {
  const double q = r / h, norm = 10.0 / (7.0 * M_PI * h * h);
  if (q < 1.0) return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) return norm * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
  return 0.0;
}

// Σ over an infinite square lattice of spacing a of a² W(|k| a, h), i.e. the
// summation density of an interior particle in units of m/a² (|k| ≤ 2h/a suffices).
inline double lattice_sum(double a, double h) {
  const int kmax = static_cast<int>(std::ceil(2.0 * h / a)) + 1;
  double s = 0.0;
  for (int l = -kmax; l <= kmax; ++l)
    for (int k = -kmax; k <= kmax; ++k) s += a * a * cubic_w(a * std::hypot(k, l), h);
  return s;
}

inline const cs::mat::MaterialModel& elastic_al() {
  static const cs::mat::MaterialModel model = [] {
    cs::mat::ModelOptions mo;
    mo.plasticity = false;
    return cs::mat::MaterialModel(cs::mat::find_material("aluminium-seed"), mo);
  }();
  return model;
}
inline double rho0() { return elastic_al().params().rho0; }

inline constexpr double kDx = 1e-6;
inline const DomainBox kBox{-1e-3, 1e-3, -1e-3, 1e-3};

using VelocityField = std::function<std::array<double, 2>(double, double)>;

// n × n square lattice of pitch `pitch` centred on the origin (particle (i, j)
// has index j n + i); masses ρ0 kDx² (the system's spacing is kDx whatever the pitch).
inline void add_block(ParticleSystem& s, int n, double pitch, const VelocityField& v,
               double x_offset = 0.0) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * pitch + x_offset, y = (j - 0.5 * (n - 1)) * pitch;
      const auto u = v(x, y);
      s.add_particle(x, y, u[0], u[1]);
    }
}

inline ParticleSystem block(int n, double pitch, const VelocityField& v) {
  ParticleSystem s(kDx);
  s.add_body("block", elastic_al(), 300.0);
  add_block(s, n, pitch, v);
  return s;
}

inline const VelocityField at_rest = [](double, double) { return std::array<double, 2>{0.0, 0.0}; };

// Particles at least `depth` lattice rows from every edge of an n × n block.
inline std::vector<std::size_t> interior(int n, int depth) {
  std::vector<std::size_t> out;
  for (int j = depth; j < n - depth; ++j)
    for (int i = depth; i < n - depth; ++i) out.push_back(static_cast<std::size_t>(j * n + i));
  return out;
}

// Σ_j m_j W_ij over particles [begin, end) (the own-body summation density, self included).
inline double brute_force_density(const ParticleData& p, std::size_t i, std::size_t begin,
                           std::size_t end, double h) {
  double rho = 0.0;
  for (std::size_t j = begin; j < end; ++j)
    rho += p.mass[j] * cubic_w(std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]), h);
  return rho;
}


}  // namespace cs_sph_switch_test
