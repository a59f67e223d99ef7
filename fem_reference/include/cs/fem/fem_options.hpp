// Switches of the FEM reference solver, read from a deck's [fem] section.
//
// This header carries no deal.II include, so that `csbench check` can validate
// a deck's [fem] section without pulling deal.II into the command-line front
// end. Every key is optional; each is documented once, at its field below,
// as `[fem] key` (what a user sets) or `[fem.experimental] key` (research
// options: no measurement in results/ makes them a user's choice, and
// `csbench check` warns when a deck sets one).
#pragma once

#include "cs/deck/case_deck.hpp"

#include <string>
#include <vector>

namespace cs::fem {

struct FemOptions {
  // --- [fem] ---------------------------------------------------------------
  /// `cfl`: Courant number of the stable step, (0, 0.8].
  double cfl = 0.6;
  /// `q_quadratic`: C0 of the bulk viscosity q = ρ l (C0 l ε̇v² − C1 c ε̇v),
  /// ε̇v < 0 (von Neumann–Richtmyer).
  double q_quadratic = 1.5;
  /// `q_linear`: C1, its linear (Landshoff) part.
  double q_linear = 0.06;
  /// `contact_penalty`: f_s of the penalty ε = f_s K / h per pass, (0, 10].
  double contact_penalty = 0.5;
  /// `erosion`: element erosion (cs/fem/erosion.hpp). An element goes when its
  /// corner folds, its stable step collapses or it still inverts after the Δt
  /// halvings; its mass and energy are booked as "eroded", the contact
  /// surfaces rebuilt, and overlap on newly exposed faces is not penalised.
  /// On by default: without it no cold-spray impact (500–1000 m/s) of the
  /// seed deck completes (the jet inverts the mesh within 6–32 ns); false
  /// gives the pure Lagrangian run.
  bool erosion = true;
  /// `fine_zone_half_width`, `fine_zone_depth` [m]: the substrate zone meshed
  /// at the particle's element size; 0 here = 0.8 D and 0.5 D.
  double fine_zone_half_width = 0.0;
  double fine_zone_depth = 0.0;
  /// `grading`: geometric growth of the substrate elements outside it, [1, 2].
  double grading = 1.15;
  /// `max_step_retries`: halvings of Δt tried when an element inverts, [0, 20].
  int max_step_retries = 4;

  // --- [fem.experimental] ----------------------------------------------------
  /// `two_pass`: symmetric node-to-segment contact, each body the slave in turn.
  bool two_pass = true;
  /// `conservative_penalty`: the penalty force as the exact gradient of its
  /// energy ½ ε g² A, the change of the node's tributary area A with its
  /// surface neighbours' positions (and its radius in RZ) included, so that a
  /// spring does no net work over a closed contact (contact.cpp).
  bool conservative_penalty = false;
  /// `vertex_contact`: the surface's vertices are closest points too. A node
  /// in the wedge behind a concave vertex of the other body's surface is
  /// pushed towards the vertex, and one round a convex vertex nearer to it
  /// than to a face it is behind is outside; false: faces only
  /// (contact_search.cpp).
  bool vertex_contact = true;
  /// `erosion_jacobian_ratio`: erode when J_min/J_max of the Gauss points
  /// falls below this, [0, 1).
  double erosion_jacobian_ratio = 0.05;
  /// `erosion_dt_ratio`: erode when the element's l/c_L0 falls below this ×
  /// the initial minimum, [0, 1).
  double erosion_dt_ratio = 0.05;
  /// `erosion_eqps`: erode when the element's mean εp exceeds this; 0 = off.
  double erosion_eqps = 0.0;
  /// `rezone`: every rezone_interval steps, move the interior nodes of the
  /// elements whose shape quality (cs/fem/rezone.hpp) is below rezone_quality
  /// towards the mean of their neighbours and remap the state conservatively
  /// (mass, momentum, Σ m e_int; src/rezone.cpp). Surfaces stay.
  bool rezone = false;
  /// `rezone_interval`: steps between rezones, >= 1.
  int rezone_interval = 10;
  /// `rezone_quality`: in (0, 1]; a square is 1, a 0.1 × 1 sheet 0.1.
  double rezone_quality = 0.3;
  /// `remesh`: global remeshing (src/remesh.cpp). When an element of a body
  /// falls below remesh_quality × its shape quality when its mesh was made,
  /// or its stable step below
  /// remesh_dt_ratio × the undeformed mesh's, the body gets a new
  /// quadrilateral mesh of its current boundary (gmsh; cs/fem/quad_mesher.hpp)
  /// at the initial mesh's element size, and its state is remapped onto it
  /// (cs/fem/field_transfer.hpp): mass and momentum kept to round-off, the
  /// energy the transfer changes booked as the `remap` sink. Not yet with
  /// cohesion (refused), and a checkpoint written after a remesh cannot be
  /// restarted (refused: the checkpoint does not hold the new mesh).
  bool remesh = false;
  /// `remesh_quality`: the fall of an element's shape quality
  /// (cs/fem/rezone.hpp) that triggers a remesh, (0, 1).
  double remesh_quality = 0.3;
  /// `remesh_dt_ratio`: the element stable step, over the undeformed mesh's
  /// smallest, that triggers a remesh, [0, 1).
  double remesh_dt_ratio = 0.3;
  /// `remesh_interval`: the fewest steps between two remeshes of a body, >= 1
  /// (20 let the jet's tip crush between two remeshes at RZ r = 12, 700 m/s).
  int remesh_interval = 5;
  /// `remesh_restore_kinetic`: the kinetic energy the transfer of the
  /// velocities loses is given back by scaling the new nodes' velocities
  /// about their mean (src/remesh_body.cpp); false: it is booked in the
  /// remap sink.
  bool remesh_restore_kinetic = true;
};

/// Reads c.fem strictly (unknown keys, wrong types and impossible values are
/// DeckErrors naming file, line and key); the defaults when the deck has no
/// [fem] section. Length defaults scale with the particle diameter. A research
/// option under [fem] itself is refused with its new place.
FemOptions parse_fem_options(const deck::Case& c);

/// The [fem.experimental] keys the deck sets, dotted ("fem.experimental.rezone"):
/// what `csbench check` warns of.
std::vector<std::string> research_options(const deck::Case& c);

}  // namespace cs::fem
