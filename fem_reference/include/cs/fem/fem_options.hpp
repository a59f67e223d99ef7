// Switches of the FEM reference solver, read from a deck's [fem] section.
//
// This header carries no deal.II include, so that `csbench check` can validate
// a deck's [fem] section without pulling deal.II into the command-line front
// end. Every key is optional; the defaults below are the documented ones.
//
//   [fem]
//   cfl = 0.6                   # Courant number of the stable step, 0 < cfl <= 0.8
//   q_quadratic = 1.5           # von Neumann–Richtmyer bulk viscosity C0
//   q_linear = 0.06             # linear (Landshoff) bulk viscosity C1
//   contact_penalty = 0.5       # penalty factor f_s: ε = f_s K / h per pass
//   two_pass = true             # symmetric (two-pass) node-to-segment contact
//   conservative_penalty = false  # the penalty force is the exact gradient of its energy
//                               # ½ ε g² A, the change of the node's tributary area A with
//                               # its surface neighbours' positions (and its radius in RZ)
//                               # included, so a spring does no net work over a closed
//                               # contact (contact.cpp)
//   vertex_contact = true       # the surface's vertices are closest points too: a node in
//                               # the wedge behind a concave vertex of the other body's
//                               # surface (projecting onto neither of its faces) is pushed
//                               # towards the vertex, and one round a convex vertex, nearer
//                               # to it than to a face it is behind (a thin part's far
//                               # side), is outside; false: faces only (contact_search.cpp)
//   erosion = true              # element erosion (cs/fem/erosion.hpp): an element goes when
//                               # its corner folds, its stable step collapses or it still
//                               # inverts after the Δt halvings; its mass and energy are
//                               # booked as "eroded", the contact surfaces rebuilt, and
//                               # overlap on newly exposed faces is not penalised. On by
//                               # default: without it no cold-spray impact (500–1000 m/s)
//                               # of the seed deck completes (the jet inverts the mesh
//                               # within 6–32 ns); false gives the pure Lagrangian run
//   erosion_jacobian_ratio = 0.05 # erode when J_min/J_max of the Gauss points falls below
//   erosion_dt_ratio = 0.05     # erode when the element's l/c_L0 < this × the initial min
//   erosion_eqps = 0            # erode when the mean εp exceeds this (0: off)
//   rezone = false              # every rezone_interval steps, move the interior nodes of
//                               # the elements whose shape quality (cs/fem/rezone.hpp) is
//                               # below rezone_quality towards the mean of their
//                               # neighbours, and remap the state conservatively (mass,
//                               # momentum, Σ m e_int; src/rezone.cpp). Surfaces stay
//   rezone_interval = 10        # steps between rezones, >= 1
//   rezone_quality = 0.3        # in (0, 1]: a square is 1, a 0.1 × 1 sheet 0.1
//   fine_zone_half_width = "20 um"  # substrate zone meshed at the particle's size
//   fine_zone_depth = "12.5 um"     #   (defaults: 0.8 D and 0.5 D)
//   grading = 1.15              # geometric growth of the substrate elements outside it
//   max_step_retries = 4        # halvings of Δt tried when an element inverts
#pragma once

#include "cs/deck/case_deck.hpp"

namespace cs::fem {

struct FemOptions {
  double cfl = 0.6;                  ///< Courant number, (0, 0.8]
  double q_quadratic = 1.5;          ///< C0 of q = ρ l (C0 l ε̇v² − C1 c ε̇v), ε̇v < 0
  double q_linear = 0.06;            ///< C1
  double contact_penalty = 0.5;      ///< f_s, penalty ε = f_s K / h [-]
  bool two_pass = true;              ///< both bodies act as slave in turn
  bool conservative_penalty = false; ///< include −½ ε g² ∂A/∂x in the penalty force
  bool vertex_contact = true;        ///< a node behind a concave vertex is pushed towards it
  bool erosion = true;               ///< element erosion (see above and cs/fem/erosion.hpp)
  double erosion_jacobian_ratio = 0.05;  ///< J_min/J_max threshold, [0, 1)
  double erosion_dt_ratio = 0.05;    ///< stable-step threshold relative to the initial one, [0, 1)
  double erosion_eqps = 0.0;         ///< mean εp threshold, 0 = off
  bool rezone = false;               ///< smooth and remap crushed elements (see above)
  int rezone_interval = 10;          ///< steps between rezones
  double rezone_quality = 0.3;       ///< elements below this shape quality are rezoned
  double fine_zone_half_width = 0.0; ///< [m]; 0 = 0.8 D
  double fine_zone_depth = 0.0;      ///< [m]; 0 = 0.5 D
  double grading = 1.15;             ///< growth ratio of substrate element sizes [-]
  int max_step_retries = 4;          ///< Δt halvings on inversion
};

/// Reads c.fem strictly (unknown keys, wrong types and impossible values are
/// DeckErrors naming file, line and key); the defaults when the deck has no
/// [fem] section. Length defaults scale with the particle diameter.
FemOptions parse_fem_options(const deck::Case& c);

}  // namespace cs::fem
