// The contact audit (contact_audit.hpp): which penalty springs make the
// contact's energy error. contact_forces() hands its observer each loaded pair
// of a pass (pair); at the pass's end (end_pass) every node loaded in this step
// or the last books
//   N = ½ f^n·Δu^n + ½ f^{n+1}·Δu^{n+1} + E^{n+1} − E^n,
// with Δu = Δx_node − (1 − ξ) Δx_a − ξ Δx_b over the step at each force's own
// face and ξ (the same trapezoid rule as work.contact, contact.cpp), and E
// the spring's ½ ε g² A; the sum over the nodes is the pairs' part of
// work.contact + contact.energy.
#include "contact_audit.hpp"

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

ContactAuditor::ContactAuditor(double bin_width) { totals_.bin_width = bin_width; }

ContactAudit ContactAuditor::report(std::size_t top) const {
  ContactAudit report = totals_;
  std::vector<ContactAuditNode> all;
  for (int pass = 0; pass < 2; ++pass)  // pass 0: particle nodes as slaves, pass 1: substrate nodes
    for (std::size_t i = 0; i < per_node_[pass].size(); ++i)
      if (per_node_[pass][i].total != 0.0) {
        all.push_back(per_node_[pass][i]);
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

void ContactAuditor::begin_pass(int pass, std::size_t n_nodes) {
  if (now_[pass].size() != n_nodes) {  // the first step
    last_[pass].assign(n_nodes, {});
    now_[pass].assign(n_nodes, {});
    per_node_[pass].assign(n_nodes, {});
  }
  for (unsigned n : now_loaded_[pass]) now_[pass][n] = {};
  now_loaded_[pass].clear();
}

void ContactAuditor::pair(int pass, const ContactPair& p) {
  now_[pass][p.node] = {true, p};
  now_loaded_[pass].push_back(p.node);
}

void ContactAuditor::end_pass(const ContactPassEnd& end) {
  const int pass = end.pass;
  auto& last = last_[pass];
  auto& now = now_[pass];
  const auto& x = *end.x_now;
  const auto& x0 = *end.x_start;
  const auto dx = [&](unsigned i, int c) { return x[i][c] - x0[i][c]; };
  const auto half_work = [&](unsigned n, const Pair& P) {
    if (!P.loaded) return 0.0;
    const double ux = dx(n, 0) - (1.0 - P.p.xi) * dx(P.p.a, 0) - P.p.xi * dx(P.p.b, 0);
    const double uy = dx(n, 1) - (1.0 - P.p.xi) * dx(P.p.a, 1) - P.p.xi * dx(P.p.b, 1);
    return 0.5 * P.p.fn * (P.p.nx * ux + P.p.ny * uy);
  };
  // The nodes loaded in either step, each once (a node loaded in both is
  // booked from the `now` list only).
  std::vector<unsigned> nodes = now_loaded_[pass];
  for (unsigned n : last_loaded_[pass])
    if (!now[n].loaded) nodes.push_back(n);
  ContactAudit& T = totals_;
  const auto bin = static_cast<std::size_t>(T.bin_width > 0.0 ? end.time / T.bin_width : 0.0);
  if (T.by_time.size() <= bin) T.by_time.resize(bin + 1, std::array<double, n_pair_changes>{});
  for (unsigned n : nodes) {
    const Pair& P0 = last[n];
    const Pair& P1 = now[n];
    const double E0 = P0.loaded ? P0.p.energy : 0.0, E1 = P1.loaded ? P1.p.energy : 0.0;
    const double N = half_work(n, P0) + half_work(n, P1) + E1 - E0;
    PairChange c;
    if (end.after_erosion) c = PairChange::after_erosion;
    else if (!P0.loaded) c = PairChange::appeared;
    else if (!P1.loaded) c = PairChange::vanished;
    else if (P0.same_target(P1)) c = P1.p.at_vertex ? PairChange::steady_vertex : PairChange::steady_face;
    else if (!P0.p.at_vertex) c = P1.p.at_vertex ? PairChange::face_to_vertex : PairChange::face_to_face;
    else c = P1.p.at_vertex ? PairChange::vertex_to_vertex : PairChange::vertex_to_face;
    const auto k = static_cast<std::size_t>(c);
    T.non_conservation[k] += N;
    ++T.pair_steps[k];
    T.by_time[bin][k] += N;
    ContactAuditNode& R = per_node_[pass][n];
    R.total += N;
    R.by_change[k] += N;
    if (N > R.largest_gain) {
      R.largest_gain = N;
      R.time_of_largest = end.time;
      R.change_of_largest = c;
      R.position_of_largest = x[n];
      R.gap_of_largest = P1.loaded ? P1.p.gap : P0.p.gap;
      R.penalty_length_of_largest = P1.loaded ? P1.p.penalty_length : P0.p.penalty_length;
    }
  }
  for (unsigned n : last_loaded_[pass]) last[n] = {};
  for (unsigned n : now_loaded_[pass]) last[n] = now[n];
  last_loaded_[pass] = now_loaded_[pass];
}

}  // namespace cs::fem
