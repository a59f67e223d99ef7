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
//   erosion = false             # EXPERIMENTAL: erode elements whose JC damage reached 1,
//                               # collapsing ones (stable step < Δt0/20) and ones that
//                               # still invert after the Δt halvings; the contact
//                               # surfaces are rebuilt. Not energy-conserving at erosion
//                               # events (newly exposed faces start penetrated).
//   fine_zone_half_width = "20 um"  # substrate zone meshed at the particle's size
//   fine_zone_depth = "12.5 um"     #   (defaults: 0.8 D and 0.5 D)
//   grading = 1.15              # geometric growth of the substrate elements outside it
//   max_step_retries = 4        # halvings of Δt tried when an element inverts
//   settle_time = "10 ns"       # stop this long after a clean separation (0: run to end)
#pragma once

#include "cs/deck/case_deck.hpp"

namespace cs::fem {

struct FemOptions {
  double cfl = 0.6;                  ///< Courant number, (0, 0.8]
  double q_quadratic = 1.5;          ///< C0 of q = ρ l (C0 l ε̇v² − C1 c ε̇v), ε̇v < 0
  double q_linear = 0.06;            ///< C1
  double contact_penalty = 0.5;      ///< f_s, penalty ε = f_s K / h [-]
  bool two_pass = true;              ///< both bodies act as slave in turn
  bool erosion = false;              ///< experimental element erosion (see above)
  double fine_zone_half_width = 0.0; ///< [m]; 0 = 0.8 D
  double fine_zone_depth = 0.0;      ///< [m]; 0 = 0.5 D
  double grading = 1.15;             ///< growth ratio of substrate element sizes [-]
  int max_step_retries = 4;          ///< Δt halvings on inversion
  double settle_time = 10.0e-9;      ///< [s] run on this long after separation, then stop
};

/// Reads c.fem strictly (unknown keys, wrong types and impossible values are
/// DeckErrors naming file, line and key); the defaults when the deck has no
/// [fem] section. Length defaults scale with the particle diameter.
FemOptions parse_fem_options(const deck::Case& c);

}  // namespace cs::fem
