#include "cs/impact/run_validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace cs::impact {

std::vector<double> top_initial_positions(const MaterialPoints& p, int substrate_body,
                                          double diameter) {
  std::vector<double> x0;
  for (std::size_t i : undeformed_top(p, substrate_body, diameter)) x0.push_back(p.x0[i]);
  return x0;
}

namespace {

struct Vertex {
  double x, y;
};

/// Distance from (px, py) to the segment a–b.
double segment_distance(double px, double py, const Vertex& a, const Vertex& b) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  const double t = len2 > 0.0 ? std::clamp(((px - a.x) * ex + (py - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  const double dx = px - (a.x + t * ex), dy = py - (a.y + t * ey);
  return std::sqrt(dx * dx + dy * dy);
}

/// Crossing-number test of a point against a closed polygon.
bool inside_polygon(double px, double py, const std::vector<Vertex>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vertex &a = poly[i], &b = poly[j];
    if ((a.y > py) != (b.y > py) && px < (b.x - a.x) * (py - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

/// How many initial top radii lie strictly between lo and hi (both in the
/// ascending list): the points a surface segment from lo to hi bridges.
std::size_t missing_between(const std::vector<double>& initial_top, double lo, double hi) {
  const auto first = std::upper_bound(initial_top.begin(), initial_top.end(), lo);
  const auto last = std::lower_bound(initial_top.begin(), initial_top.end(), hi);
  return last > first ? static_cast<std::size_t>(last - first) : 0;
}

struct Interpenetration {
  double depth = 0.0;           ///< deepest particle material under the surface, d − a [m]
  std::size_t deep_points = 0;  ///< particle points deeper than half a spacing
};

/// How far the particle's points went into the substrate under the surface
/// through `top` (undeformed_top, in initial order).
Interpenetration interpenetration(const MaterialPoints& p, const std::vector<std::size_t>& top,
                                  int particle_body, double diameter, double spacing,
                                  deck::Geometry geometry, const std::vector<double>& initial_top) {
  Interpenetration out;
  if (top.size() < 2) return out;
  // The surface and, per segment, whether it bridges eroded points.
  std::vector<Vertex> surface;
  std::vector<char> bridge;
  if (geometry == deck::Geometry::axisymmetric && p.x[top.front()] > 0.0) {
    surface.push_back({0.0, p.y[top.front()] + p.half_size[top.front()]});  // flat to the axis
    bridge.push_back(missing_between(initial_top, -std::numeric_limits<double>::infinity(), p.x0[top.front()]) > 0);
  }
  for (std::size_t k = 0; k < top.size(); ++k) {
    const std::size_t i = top[k];
    surface.push_back({p.x[i], p.y[i] + p.half_size[i]});
    if (k + 1 < top.size()) bridge.push_back(missing_between(initial_top, p.x0[i], p.x0[top[k + 1]]) > 0);
  }
  // Closed under the substrate: the polygon of the substrate's side.
  double floor = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i) floor = std::min(floor, p.y[i] - p.half_size[i]);
  for (const Vertex& v : surface) floor = std::min(floor, v.y);
  floor -= diameter;
  std::vector<Vertex> polygon = surface;
  polygon.push_back({surface.back().x, floor});
  polygon.push_back({surface.front().x, floor});

  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != particle_body || !inside_polygon(p.x[i], p.y[i], polygon)) continue;
    double nearest = std::numeric_limits<double>::max();
    bool bridged = false;
    for (std::size_t k = 0; k + 1 < surface.size(); ++k) {
      const double d = segment_distance(p.x[i], p.y[i], surface[k], surface[k + 1]);
      if (d < nearest) nearest = d, bridged = bridge[k] != 0;
    }
    if (bridged) continue;  // under an eroded gap: the surface there is unknown
    const double depth = nearest - p.half_size[i];
    out.depth = std::max(out.depth, depth);
    if (depth > 0.5 * spacing) ++out.deep_points;
  }
  return out;
}

/// The initial top points with |x0| <= foot_radius that are no longer among
/// `top` (undeformed_top now, x0 ascending).
std::size_t lost_top_points(const MaterialPoints& p, const std::vector<std::size_t>& top,
                            double foot_radius, const std::vector<double>& initial_top) {
  std::vector<double> now;
  for (std::size_t i : top) now.push_back(p.x0[i]);
  std::size_t lost = 0;
  for (double x0 : initial_top)
    if (std::abs(x0) <= foot_radius && !std::binary_search(now.begin(), now.end(), x0)) ++lost;
  return lost;
}

}  // namespace

io::Validity assess_validity(const MaterialPoints& p, const ValidityInputs& in,
                             const std::vector<double>& initial_top) {
  io::Validity v;
  v.initial_energy = in.initial_energy;
  v.rebound_energy = in.cor * in.cor * in.initial_energy;
  v.energy_error_over_rebound = in.cor > 0.0 ? in.energy_error_rel / (in.cor * in.cor)
                                             : std::numeric_limits<double>::infinity();
  const std::vector<std::size_t> top = undeformed_top(p, in.substrate_body, in.diameter);
  const Interpenetration ip =
      interpenetration(p, top, in.particle_body, in.diameter, in.spacing, in.geometry, initial_top);
  v.interpenetration_m = ip.depth;
  v.tangle_depth_m = 0.5 * in.spacing;
  v.tangled_points = static_cast<long long>(ip.deep_points);
  v.lost_top_points = static_cast<long long>(lost_top_points(p, top, in.foot_radius, initial_top));
  return v;
}

}  // namespace cs::impact
