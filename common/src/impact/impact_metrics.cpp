#include "cs/impact/impact_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace cs::impact {

namespace {

// Union–find with path halving over the body's points.
struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index as root: deterministic
  }
};

}  // namespace

std::vector<std::size_t> splat_cluster(const MaterialPoints& p, int body) {
  std::vector<std::size_t> pts;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == body) pts.push_back(i);
  if (pts.empty() || !(p.link_length > 0.0)) return pts;
  // Cells of size link_length: linked points lie in the same or a neighbouring cell.
  const double L = p.link_length, L2 = L * L;
  double x_lo = std::numeric_limits<double>::max(), y_lo = x_lo;
  for (std::size_t i : pts) x_lo = std::min(x_lo, p.x[i]), y_lo = std::min(y_lo, p.y[i]);
  // In unsigned arithmetic: a neighbour cell's index can be −1, and shifting a
  // negative signed value is undefined (UBSan); the bits are the same.
  const auto key = [](std::int64_t cx, std::int64_t cy) {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                     (static_cast<std::uint64_t>(cy) & 0xffffffffu));
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  std::vector<std::int64_t> cx(pts.size()), cy(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    cx[k] = static_cast<std::int64_t>(std::floor((p.x[pts[k]] - x_lo) / L));
    cy[k] = static_cast<std::int64_t>(std::floor((p.y[pts[k]] - y_lo) / L));
    cells[key(cx[k], cy[k])].push_back(k);
  }
  DisjointSets sets(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(key(cx[k] + dx, cy[k] + dy));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          if (j <= k) continue;
          const double ddx = p.x[pts[j]] - p.x[pts[k]], ddy = p.y[pts[j]] - p.y[pts[k]];
          if (ddx * ddx + ddy * ddy < L2) sets.unite(k, j);
        }
      }
  std::vector<std::size_t> size(pts.size(), 0);
  for (std::size_t k = 0; k < pts.size(); ++k) ++size[sets.find(k)];
  const std::size_t root =
      static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::size_t> cluster;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (sets.find(k) == root) cluster.push_back(pts[k]);
  return cluster;
}

std::vector<std::size_t> undeformed_top(const MaterialPoints& p, int substrate_body, double diameter) {
  const double on_top = 1e-9 * diameter;  // exact on a lattice or a mesh; well below any spacing
  std::vector<std::size_t> top;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == substrate_body && std::abs(p.y0[i] + p.half_size[i]) <= on_top) top.push_back(i);
  std::stable_sort(top.begin(), top.end(), [&](std::size_t a, std::size_t b) { return p.x0[a] < p.x0[b]; });
  return top;
}

ImpactMetrics measure_impact(const MaterialPoints& p, int particle_body, int substrate_body,
                             double diameter, deck::Geometry geometry) {
  ImpactMetrics m;
  const std::vector<std::size_t> splat = splat_cluster(p, particle_body);
  m.splat_points = splat.size();
  for (std::size_t i = 0; i < p.size(); ++i) m.detached_points += p.body[i] == particle_body;
  m.detached_points -= splat.size();

  double x_lo = std::numeric_limits<double>::max(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (std::size_t i : splat) {
    x_lo = std::min(x_lo, p.x[i] - p.half_size[i]);
    x_hi = std::max(x_hi, p.x[i] + p.half_size[i]);
    y_lo = std::min(y_lo, p.y[i] - p.half_size[i]);
    y_hi = std::max(y_hi, p.y[i] + p.half_size[i]);
  }
  if (!splat.empty()) {
    m.foot_radius = geometry == deck::Geometry::axisymmetric ? x_hi : 0.5 * (x_hi - x_lo);
    m.flattening_ratio = 2.0 * m.foot_radius / diameter;
    m.final_length = y_hi - y_lo;
    m.penetration_depth = std::max(0.0, -y_lo);
  }
  for (std::size_t i : undeformed_top(p, substrate_body, diameter))
    m.crater_depth = std::max(m.crater_depth, -(p.y[i] + p.half_size[i]));

  for (std::size_t i = 0; i < p.size(); ++i) {
    m.max_temperature = std::max(m.max_temperature, p.temperature[i]);
    m.max_eqps = std::max(m.max_eqps, p.eqps[i]);
  }
  return m;
}

}  // namespace cs::impact
