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

/// Adds nx × ny lattice points filling [x_min, x_min + nx dx] × [y_min, y_min + ny dx].
std::size_t add_rectangle(ParticleSystem& s, double x_min, double y_min, int nx, int ny,
                          double vx, double vy, Constraint constraint = Constraint::free);

}  // namespace cs::sph
