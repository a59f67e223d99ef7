// Which penalty springs make the FEM contact's energy error (a diagnostic,
// off unless ExplicitSolver::enable_contact_audit() is called; it changes no
// result). Per pass and slave node, each step books the pair's own
// non-conservation: the trapezoid-rule work of its push over the step,
// ½ (f^n + f^{n+1})·(Δx_node − (1 − ξ) Δx_a − ξ Δx_b) with each force at its
// own face and ξ, plus the change of its spring's energy ½ ε g² A. For a
// spring that stays on one face this is the quadrature's O(Δt²); a spring
// that appears loaded, vanishes loaded or jumps to another face (or vertex,
// [fem.experimental] vertex_contact) at another depth books the jump. The classes sum to
// the contact's non-conservation (ExplicitSolver::contact_work() plus the
// springs' energy) less the area term of [fem.experimental] conservative_penalty and the
// bonds', which the report gives as the rest.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace cs::fem {

/// What a slave node's pair did between two steps.
enum class PairChange : int {
  steady_face,       ///< loaded on the same face both steps
  steady_vertex,     ///< loaded at the same concave vertex both steps
  face_to_face,      ///< loaded, on another face than the step before
  face_to_vertex,    ///< from a face to a vertex's wedge
  vertex_to_face,    ///< out of a wedge onto a face
  vertex_to_vertex,  ///< from one vertex's wedge to another's
  appeared,          ///< loaded now, not the step before
  vanished,          ///< loaded the step before, not now
  after_erosion,     ///< any change over the step whose surfaces an erosion rebuilt
};
inline constexpr int n_pair_changes = 9;
std::string to_string(PairChange change);

/// One slave node's account, for the nodes that made most of it.
struct ContactAuditNode {
  unsigned node = 0;
  int slave_body = 0;  ///< 0 particle, 1 substrate
  double total = 0.0;  ///< its pairs' non-conservation, cumulative [J(/m)]
  std::array<double, n_pair_changes> by_change{};
  /// Its largest gain in one step, and the pair then.
  double largest_gain = 0.0;
  double time_of_largest = 0.0;  ///< [s]
  PairChange change_of_largest = PairChange::steady_face;
  std::array<double, 2> position_of_largest{};  ///< [m]
  double gap_of_largest = 0.0;                  ///< the penalised gap after it [m]
  double penalty_length_of_largest = 0.0;       ///< h of ε = f_s K/h [m]
};

struct ContactAudit {
  /// Cumulative non-conservation per class [J(/m)], and the pair-steps in it.
  std::array<double, n_pair_changes> non_conservation{};
  std::array<long long, n_pair_changes> pair_steps{};
  /// The same per time bin (bin k covers [k w, (k + 1) w)).
  double bin_width = 0.0;
  std::vector<std::array<double, n_pair_changes>> by_time;
  /// The nodes with the largest |total|, largest first.
  std::vector<ContactAuditNode> nodes;
};

}  // namespace cs::fem
