// Which penalty springs make the FEM contact's energy error: a diagnostic that
// watches the solver from outside, as its contact observer
// (cs/fem/contact_observer.hpp; ExplicitSolver::set_contact_observer), and
// changes no result. Per pass and slave node, each step books the pair's own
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

#include "cs/fem/contact_observer.hpp"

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

/// The audit itself: set it as the solver's contact observer before the first
/// step (a spring loaded then books as appeared), read report() after.
class ContactAuditor : public ContactObserver {
public:
  /// Time bins [s] of `bin_width`.
  explicit ContactAuditor(double bin_width);
  /// The accounts so far, with the `top_nodes` nodes of the largest |total|.
  ContactAudit report(std::size_t top_nodes) const;

  void begin_pass(int pass, std::size_t n_nodes) override;
  void pair(int pass, const ContactPair& p) override;
  void end_pass(const ContactPassEnd& end) override;

private:
  /// A slave node's loaded pair in one step.
  struct Pair {
    bool loaded = false;
    ContactPair p;
    bool same_target(const Pair& o) const {
      if (p.at_vertex != o.p.at_vertex) return false;
      if (!p.at_vertex) return p.a == o.p.a && p.b == o.p.b;
      return (p.xi > 0.5 ? p.b : p.a) == (o.p.xi > 0.5 ? o.p.b : o.p.a);
    }
  };
  std::array<std::vector<Pair>, 2> last_, now_;  // per pass, per node
  std::array<std::vector<unsigned>, 2> last_loaded_, now_loaded_;
  std::array<std::vector<ContactAuditNode>, 2> per_node_;
  ContactAudit totals_;
};

}  // namespace cs::fem
