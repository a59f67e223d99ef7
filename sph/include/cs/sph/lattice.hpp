// Square-lattice particle generation: a disc (the powder particle) and a
// rectangle (the substrate). Points sit at cell centres of a dx grid, so a
// shape's particles lie dx/2 inside its boundary, N = D/dx points span a
// diameter D and each particle carries the area dx².
#pragma once

#include "cs/sph/particle_system.hpp"

namespace cs::sph {

/// Adds the lattice points inside the disc (cx, cy, diameter) to the current
/// body, all moving with (vx, vy); its lowest row lies at cy − D/2 + dx/2.
/// Returns the number added.
std::size_t add_disc(ParticleSystem& s, double cx, double cy, double diameter, double vx,
                     double vy);

/// Adds a disc of concentric rings: N = D/dx points across, ring k at radius
/// (k + ½)dx (N even) or k dx (N odd, plus a centre point), round(2πr/dx)
/// points per ring, each carrying its share of the ring's annulus area, so the
/// disc mass is exactly ρ0 πD²/4 and its surface is smooth (a square lattice
/// leaves flat facets that hit the substrate like a flat punch).
std::size_t add_ring_disc(ParticleSystem& s, double cx, double cy, double diameter, double vx,
                          double vy);

/// Adds the meridian half (x > 0) of the disc of `diameter` centred at
/// (0, cy) on the axis: the sphere's rings in an axisymmetric system. Columns
/// sit at (i + ½)dx, so the reflections across the axis continue the lattice;
/// rows as in add_disc. Returns the number added.
std::size_t add_half_disc(ParticleSystem& s, double cy, double diameter, double vx, double vy);

/// Adds the meridian half of a ring disc centred at (0, cy) on the axis: K =
/// round(D/2dx) half rings at radii (k + ½) D/2K, round(π ρ_k/dx) points on
/// each at the polar angles −π/2 + (q + ½)π/n (none on the axis; the lowest
/// about dx/2 from it), the smooth sphere surface of add_ring_disc. Each
/// ring's points share the volume of its spherical shell in proportion to
/// their distance from the axis (ring mass ∝ r), so the sphere's mass is
/// exactly ρ0 πD³/6. Returns the number added.
std::size_t add_half_ring_disc(ParticleSystem& s, double cy, double diameter, double vx,
                               double vy);

/// Adds nx × ny lattice points filling [x_min, x_min + nx dx] × [y_min, y_min + ny dx].
std::size_t add_rectangle(ParticleSystem& s, double x_min, double y_min, int nx, int ny,
                          double vx, double vy, Constraint constraint = Constraint::free);

}  // namespace cs::sph
