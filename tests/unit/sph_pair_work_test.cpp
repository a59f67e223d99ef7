// The momentum pass runs over the neighbours inside the kernel support only,
// which the velocity-gradient pass keeps from the Verlet list (the list also
// holds the skin). On a square lattice both counts are known by brute force,
// and in the interior they are the lattice's: 20 points within 2h = 2.6 dx
// and 24 within the list radius 2h + 0.3 dx = 2.9 dx (no lattice distance
// lies near either radius: i² + j² is 5, 8 or 9 around 6.76 and 8.41). The
// constructor's zero-length step is one pair pass.
#include "cs/mat/material_library.hpp"
#include "cs/sph/lattice.hpp"
#include "cs/sph/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace cs::sph;

TEST(SphPairWork, NeighboursInsideTheSupportAreTheBruteForceCount) {
  const double dx = 1e-6;
  const int n_side = 30;
  ParticleSystem s(dx);
  s.add_body("block", cs::mat::MaterialModel(cs::mat::find_material("aluminium-seed")), 300.0);
  add_rectangle(s, 0.0, 0.0, n_side, n_side, 0.0, 0.0);
  const SphOptions o;  // h = 1.3 dx, skin 0.3 dx
  Solver solver(std::move(s), o, ContactSetup{}, DomainBox{-1e-3, 1e-3, -1e-3, 1e-3});

  const auto& p = solver.system().particles;
  const double support = 2.0 * o.h_over_dx * dx, list = support + o.neighbor_skin * dx;
  long long inside = 0, listed = 0, interior_inside = 0, interior_listed = 0, interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    long long in_i = 0, li_i = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double r = std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]);
      in_i += r < support;
      li_i += r < list;
    }
    inside += in_i;
    listed += li_i;
    const bool deep = std::abs(p.x[i] - 15 * dx) < 10 * dx && std::abs(p.y[i] - 15 * dx) < 10 * dx;
    if (deep) interior_inside += in_i, interior_listed += li_i, ++interior;
  }
  const double n = static_cast<double>(p.size());
  EXPECT_DOUBLE_EQ(solver.neighbors_per_particle_step(), static_cast<double>(inside) / n);
  EXPECT_DOUBLE_EQ(solver.list_entries_per_particle_step(), static_cast<double>(listed) / n);
  EXPECT_EQ(interior_inside, 20 * interior);
  EXPECT_EQ(interior_listed, 24 * interior);
}

}  // namespace
