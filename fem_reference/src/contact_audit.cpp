// The contact audit (cs/fem/contact_audit.hpp): which penalty springs make
// the contact's energy error. contact_forces() hands it each loaded pair of
// a pass (audit_pair); at the pass's end (audit_end_pass) every node loaded
// in this step or the last books
//   N = ½ f^n·Δu^n + ½ f^{n+1}·Δu^{n+1} + E^{n+1} − E^n,
// with Δu = Δx_node − (1 − ξ) Δx_a − ξ Δx_b over the step at each force's own
// face and ξ (the same trapezoid rule as work.contact, contact.cpp), and E
// the spring's ½ ε g² A; the sum over the nodes is the pairs' part of
// work.contact + contact.energy. Off, nothing of it runs.
#include "solver_state.hpp"

#include <algorithm>
#include <cmath>

namespace cs::fem {

std::string to_string(PairChange change) {
  switch (change) {
    case PairChange::steady_face: return "steady on a face";
    case PairChange::steady_vertex: return "steady at a vertex";
    case PairChange::face_to_face: return "face to face";
    case PairChange::face_to_vertex: return "face to vertex";
    case PairChange::vertex_to_face: return "vertex to face";
    case PairChange::vertex_to_vertex: return "vertex to vertex";
    case PairChange::appeared: return "appeared loaded";
    case PairChange::vanished: return "vanished loaded";
    case PairChange::after_erosion: return "after an erosion";
  }
  return "?";
}

void ExplicitSolver::enable_contact_audit(double bin_width) {
  internal::ContactAuditState& A = impl_->audit;
  A.on = true;
  A.totals = ContactAudit{};
  A.totals.bin_width = bin_width;
  for (int pass = 0; pass < 2; ++pass) {
    A.last[pass].assign(impl_->n_nodes, {});
    A.now[pass].assign(impl_->n_nodes, {});
    A.last_loaded[pass].clear();
    A.now_loaded[pass].clear();
    A.per_node[pass].assign(impl_->n_nodes, {});
  }
}

ContactAudit ExplicitSolver::contact_audit(std::size_t top) const {
  const internal::ContactAuditState& A = impl_->audit;
  ContactAudit report = A.totals;
  std::vector<ContactAuditNode> all;
  for (int pass = 0; pass < 2; ++pass)  // pass 0: particle nodes as slaves, pass 1: substrate nodes
    for (std::size_t i = 0; i < A.per_node[pass].size(); ++i)
      if (A.per_node[pass][i].total != 0.0) {
        all.push_back(A.per_node[pass][i]);
        all.back().node = static_cast<unsigned>(i);
        all.back().slave_body = pass;
      }
  const auto larger = [](const ContactAuditNode& p, const ContactAuditNode& q) {
    return std::abs(p.total) > std::abs(q.total);
  };
  const std::size_t k = std::min(top, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<long>(k), all.end(), larger);
  all.resize(k);
  report.nodes = std::move(all);
  return report;
}

void ExplicitSolver::Impl::audit_begin_pass(int pass) {
  for (unsigned n : audit.now_loaded[pass]) audit.now[pass][n] = {};
  audit.now_loaded[pass].clear();
}

void ExplicitSolver::Impl::audit_pair(int pass, unsigned n, const internal::SegmentHit& hit,
                                      const std::array<unsigned, 2>& face, double fn, double energy,
                                      double g_pen) {
  internal::AuditedPair& P = audit.now[pass][n];
  P = {true, hit.at_vertex, face[0], face[1], hit.xi, fn, hit.nx, hit.ny, energy, g_pen, hit.penalty_length};
  audit.now_loaded[pass].push_back(n);
}

void ExplicitSolver::Impl::audit_end_pass(int pass) {
  auto& last = audit.last[pass];
  auto& now = audit.now[pass];
  const auto dx = [&](unsigned i, int c) { return x[i][c] - clock.x_save[i][c]; };
  const auto half_work = [&](unsigned n, const internal::AuditedPair& P) {
    if (!P.loaded) return 0.0;
    const double ux = dx(n, 0) - (1.0 - P.xi) * dx(P.a, 0) - P.xi * dx(P.b, 0);
    const double uy = dx(n, 1) - (1.0 - P.xi) * dx(P.a, 1) - P.xi * dx(P.b, 1);
    return 0.5 * P.fn * (P.nx * ux + P.ny * uy);
  };
  // The nodes loaded in either step, each once (a node loaded in both is
  // booked from the `now` list only).
  std::vector<unsigned> nodes = audit.now_loaded[pass];
  for (unsigned n : audit.last_loaded[pass])
    if (!now[n].loaded) nodes.push_back(n);
  ContactAudit& T = audit.totals;
  const auto bin = static_cast<std::size_t>(T.bin_width > 0.0 ? clock.t / T.bin_width : 0.0);
  if (T.by_time.size() <= bin) T.by_time.resize(bin + 1, std::array<double, n_pair_changes>{});
  for (unsigned n : nodes) {
    const internal::AuditedPair& P0 = last[n];
    const internal::AuditedPair& P1 = now[n];
    const double N = half_work(n, P0) + half_work(n, P1) + P1.energy - P0.energy;
    PairChange c;
    if (contact.fresh_pending) c = PairChange::after_erosion;
    else if (!P0.loaded) c = PairChange::appeared;
    else if (!P1.loaded) c = PairChange::vanished;
    else if (P0.same_target(P1)) c = P1.at_vertex ? PairChange::steady_vertex : PairChange::steady_face;
    else if (!P0.at_vertex) c = P1.at_vertex ? PairChange::face_to_vertex : PairChange::face_to_face;
    else c = P1.at_vertex ? PairChange::vertex_to_vertex : PairChange::vertex_to_face;
    const auto k = static_cast<std::size_t>(c);
    T.non_conservation[k] += N;
    ++T.pair_steps[k];
    T.by_time[bin][k] += N;
    ContactAuditNode& R = audit.per_node[pass][n];
    R.total += N;
    R.by_change[k] += N;
    if (N > R.largest_gain) {
      R.largest_gain = N;
      R.time_of_largest = clock.t;
      R.change_of_largest = c;
      R.position_of_largest = x[n];
      R.gap_of_largest = P1.loaded ? P1.gap : P0.gap;
      R.penalty_length_of_largest = P1.loaded ? P1.penalty_length : P0.penalty_length;
    }
  }
  for (unsigned n : audit.last_loaded[pass]) last[n] = {};
  for (unsigned n : audit.now_loaded[pass]) last[n] = now[n];
  audit.last_loaded[pass] = audit.now_loaded[pass];
}

}  // namespace cs::fem
