#include "cs/sph/lattice.hpp"

#include <algorithm>
#include <cmath>

namespace cs::sph {

namespace {

// The lattice points inside the disc of `diameter` centred at (cx, cy): N =
// D/dx points across, half-integer offsets for even N, integer ones for odd
// N; `meridian_half`: only the columns x = cx + (i + ½)dx, i ≥ 0, so that the
// reflections across x = cx continue the lattice (the axisymmetric sphere).
std::size_t add_lattice_disc(ParticleSystem& s, double cx, double cy, double diameter, double vx,
                             double vy, bool meridian_half) {
  const double dx = s.spacing();
  const double radius = 0.5 * diameter;
  const long across = std::lround(diameter / dx);
  const double shift = across % 2 == 0 ? 0.5 : 0.0;
  const int half = static_cast<int>(std::ceil(radius / dx)) + 1;
  std::size_t added = 0;
  for (int j = -half; j <= half; ++j) {
    for (int i = meridian_half ? 0 : -half; i <= half; ++i) {
      const double px = (i + (meridian_half ? 0.5 : shift)) * dx, py = (j + shift) * dx;
      // Cell-centre test with a tolerance, so that N = D/dx points span the diameter.
      if (px * px + py * py <= radius * radius * (1.0 + 1e-12)) {
        s.add_particle(cx + px, cy + py, vx, vy);
        ++added;
      }
    }
  }
  return added;
}

}  // namespace

std::size_t add_disc(ParticleSystem& s, double cx, double cy, double diameter, double vx,
                     double vy) {
  return add_lattice_disc(s, cx, cy, diameter, vx, vy, false);
}

std::size_t add_half_disc(ParticleSystem& s, double cy, double diameter, double vx, double vy) {
  return add_lattice_disc(s, 0.0, cy, diameter, vx, vy, true);
}

std::size_t add_half_ring_disc(ParticleSystem& s, double cy, double diameter, double vx,
                               double vy) {
  const double dx = s.spacing();
  const long rings = std::max(1L, std::lround(0.5 * diameter / dx));
  const double dr = 0.5 * diameter / static_cast<double>(rings);
  std::size_t added = 0;
  for (long k = 0; k < rings; ++k) {
    const double rho = (static_cast<double>(k) + 0.5) * dr;
    const long n = std::max(1L, std::lround(M_PI * rho / dx));
    const double inner = rho - 0.5 * dr, outer = rho + 0.5 * dr;
    const double shell = 4.0 / 3.0 * M_PI * (outer * outer * outer - inner * inner * inner);
    double sum_r = 0.0;
    for (long q = 0; q < n; ++q)
      sum_r += rho * std::sin((static_cast<double>(q) + 0.5) * M_PI / static_cast<double>(n));
    // Ring mass ρ0 × area × 2π r (ParticleSystem): one area per point so
    // that the points' ring masses add up to ρ0 × shell.
    const double area = shell / (2.0 * M_PI * sum_r);
    for (long q = 0; q < n; ++q) {
      const double a = -0.5 * M_PI + (static_cast<double>(q) + 0.5) * M_PI / static_cast<double>(n);
      s.add_particle(rho * std::cos(a), cy + rho * std::sin(a), vx, vy, Constraint::free, area);
      ++added;
    }
  }
  return added;
}

std::size_t add_ring_disc(ParticleSystem& s, double cx, double cy, double diameter, double vx,
                          double vy) {
  const double dx = s.spacing();
  const long across = std::max(1L, std::lround(diameter / dx));
  const bool even = across % 2 == 0;
  std::size_t added = 0;
  if (!even) {
    s.add_particle(cx, cy, vx, vy, Constraint::free, M_PI * 0.25 * dx * dx);
    ++added;
  }
  const long rings = even ? across / 2 : (across - 1) / 2;
  for (long k = even ? 0 : 1; k < (even ? rings : rings + 1); ++k) {
    const double r = (static_cast<double>(k) + (even ? 0.5 : 0.0)) * dx;
    const long n = std::max(1L, std::lround(2.0 * M_PI * r / dx));
    const double annulus = 2.0 * M_PI * r * dx;  // π((r + dx/2)² − (r − dx/2)²)
    // Alternate rings start half a pitch apart so the points do not line up
    // radially; the outermost ring has a point at the bottom (lowest point R − dx/2 below cy).
    const long from_outer = (even ? rings - 1 : rings) - k;
    const double phase = (from_outer % 2 == 0 ? 0.0 : 0.5) * 2.0 * M_PI / static_cast<double>(n);
    for (long q = 0; q < n; ++q) {
      const double a = -0.5 * M_PI + phase + 2.0 * M_PI * static_cast<double>(q) / static_cast<double>(n);
      s.add_particle(cx + r * std::cos(a), cy + r * std::sin(a), vx, vy, Constraint::free,
                     annulus / static_cast<double>(n));
      ++added;
    }
  }
  return added;
}

std::size_t add_rectangle(ParticleSystem& s, double x_min, double y_min, int nx, int ny,
                          double vx, double vy, Constraint constraint) {
  const double dx = s.spacing();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.add_particle(x_min + (i + 0.5) * dx, y_min + (j + 0.5) * dx, vx, vy, constraint);
  return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
}

}  // namespace cs::sph
