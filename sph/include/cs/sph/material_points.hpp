// The SPH particles as the material points of the outcome layer
// (cs/impact/material_points.hpp): each particle stands for its lattice cell,
// half_size = dx/2, and two particles are linked within the kernel support 2h,
// beyond which they exert no force on each other.
#pragma once

#include "cs/impact/material_points.hpp"
#include "cs/sph/particle_system.hpp"

namespace cs::sph {

impact::MaterialPoints material_points(const ParticleSystem& s, double kernel_support);

}  // namespace cs::sph
