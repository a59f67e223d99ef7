// The geometry of the global remesh (cs/fem/remesh_geometry.hpp).
#include "cs/fem/remesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace cs::fem {

PolygonMoments polygon_moments(const Point2* p, std::size_t n, bool axisymmetric) {
  double a = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& u = p[i];
    const Point2& w = p[(i + 1) % n];
    const double c = u[0] * w[1] - w[0] * u[1];
    a += c;
    sx += (u[0] + w[0]) * c;
    sy += (u[1] + w[1]) * c;
    if (axisymmetric) {
      sxx += (u[0] * u[0] + u[0] * w[0] + w[0] * w[0]) * c;
      sxy += (u[0] * w[1] + 2.0 * u[0] * u[1] + 2.0 * w[0] * w[1] + w[0] * u[1]) * c;
    }
  }
  PolygonMoments m;
  if (axisymmetric) {
    constexpr double two_pi = 2.0 * M_PI;
    m.volume = two_pi * sx / 6.0;
    m.mx = two_pi * sxx / 12.0;
    m.my = two_pi * sxy / 24.0;
  } else {
    m.volume = 0.5 * a;
    m.mx = sx / 6.0;
    m.my = sy / 6.0;
  }
  return m;
}

std::vector<Point2> clip_to_convex(const std::vector<Point2>& subject, const std::vector<Point2>& clip) {
  std::vector<Point2> out = subject, in;
  const std::size_t nc = clip.size();
  for (std::size_t k = 0; k < nc && !out.empty(); ++k) {
    const Point2& a = clip[k];
    const Point2& b = clip[(k + 1) % nc];
    // Inside: on the left of a → b (the clip runs counter-clockwise).
    auto side = [&](const Point2& p) { return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]); };
    in.swap(out);
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Point2& p = in[i];
      const Point2& q = in[(i + 1) % in.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0.0) out.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) {
        const double t = sp / (sp - sq);
        out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
      }
    }
  }
  return out;
}

std::array<double, 4> q1_shape(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 - xi) * (1 + eta),
          0.25 * (1 + xi) * (1 + eta)};
}

bool q1_inverse_map(const std::array<Point2, 4>& v, const Point2& x, double& xi, double& eta) {
  xi = eta = 0.0;
  double scale = 0.0;
  for (const auto& p : v) scale = std::max({scale, std::abs(p[0] - v[0][0]), std::abs(p[1] - v[0][1])});
  for (int it = 0; it < 30; ++it) {
    const auto N = q1_shape(xi, eta);
    double fx = -x[0], fy = -x[1];
    for (int a = 0; a < 4; ++a) fx += N[a] * v[a][0], fy += N[a] * v[a][1];
    // ∂x/∂ξ, ∂x/∂η of the bilinear map.
    const double dxi[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), -0.25 * (1 + eta), 0.25 * (1 + eta)};
    const double deta[4] = {-0.25 * (1 - xi), -0.25 * (1 + xi), 0.25 * (1 - xi), 0.25 * (1 + xi)};
    double j00 = 0, j01 = 0, j10 = 0, j11 = 0;
    for (int a = 0; a < 4; ++a) {
      j00 += dxi[a] * v[a][0], j01 += deta[a] * v[a][0];
      j10 += dxi[a] * v[a][1], j11 += deta[a] * v[a][1];
    }
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 1e-300)) return false;
    const double dx = (j11 * fx - j01 * fy) / det, dy = (-j10 * fx + j00 * fy) / det;
    xi -= dx, eta -= dy;
    if (!std::isfinite(xi) || !std::isfinite(eta) || std::abs(xi) > 10.0 || std::abs(eta) > 10.0) return false;
    if (std::hypot(fx, fy) <= 1e-14 * scale && std::abs(dx) + std::abs(dy) < 1e-13) return true;
    if (std::abs(dx) + std::abs(dy) < 1e-15) return true;
  }
  return false;
}

ElementBins::ElementBins(const std::vector<std::array<double, 4>>& boxes, double cell)
    : cell_(cell), boxes_(boxes), seen_(boxes.size(), 0) {
  double x1 = -std::numeric_limits<double>::max(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::max();
  for (const auto& b : boxes) {
    x0_ = std::min(x0_, b[0]), y0_ = std::min(y0_, b[1]);
    x1 = std::max(x1, b[2]), y1 = std::max(y1, b[3]);
  }
  if (boxes.empty()) x0_ = y0_ = x1 = y1 = 0.0;
  nx_ = std::max(1L, static_cast<long>((x1 - x0_) / cell_) + 1);
  ny_ = std::max(1L, static_cast<long>((y1 - y0_) / cell_) + 1);
  bins_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  for (std::size_t e = 0; e < boxes.size(); ++e) {
    const auto& b = boxes[e];
    const long i0 = std::clamp(static_cast<long>((b[0] - x0_) / cell_), 0L, nx_ - 1);
    const long i1 = std::clamp(static_cast<long>((b[2] - x0_) / cell_), 0L, nx_ - 1);
    const long j0 = std::clamp(static_cast<long>((b[1] - y0_) / cell_), 0L, ny_ - 1);
    const long j1 = std::clamp(static_cast<long>((b[3] - y0_) / cell_), 0L, ny_ - 1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) bins_[static_cast<std::size_t>(j * nx_ + i)].push_back(e);
  }
}

void ElementBins::query(const std::array<double, 4>& box, std::vector<std::size_t>& out) const {
  out.clear();
  const long i0 = std::clamp(static_cast<long>(std::floor((box[0] - x0_) / cell_)), 0L, nx_ - 1);
  const long i1 = std::clamp(static_cast<long>(std::floor((box[2] - x0_) / cell_)), 0L, nx_ - 1);
  const long j0 = std::clamp(static_cast<long>(std::floor((box[1] - y0_) / cell_)), 0L, ny_ - 1);
  const long j1 = std::clamp(static_cast<long>(std::floor((box[3] - y0_) / cell_)), 0L, ny_ - 1);
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i)
      for (std::size_t e : bins_[static_cast<std::size_t>(j * nx_ + i)]) {
        if (seen_[e]) continue;
        const auto& b = boxes_[e];
        if (b[0] > box[2] || b[2] < box[0] || b[1] > box[3] || b[3] < box[1]) continue;
        seen_[e] = 1;
        out.push_back(e);
      }
  for (std::size_t e : out) seen_[e] = 0;
  std::sort(out.begin(), out.end());
}

std::vector<std::vector<unsigned>> boundary_loops(const std::vector<std::array<unsigned, 4>>& conn,
                                                  const std::vector<std::size_t>& elements) {
  // The counter-clockwise cycle of a lexicographic Q1 element: 0 → 1 → 3 → 2.
  constexpr int cycle[4] = {0, 1, 3, 2};
  std::map<std::pair<unsigned, unsigned>, int> count;  // undirected edge → elements holding it
  for (std::size_t e : elements)
    for (int k = 0; k < 4; ++k) {
      const unsigned a = conn[e][cycle[k]], b = conn[e][cycle[(k + 1) % 4]];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::map<unsigned, unsigned> next;  // directed boundary edge a → b, the set on its left
  for (std::size_t e : elements)
    for (int k = 0; k < 4; ++k) {
      const unsigned a = conn[e][cycle[k]], b = conn[e][cycle[(k + 1) % 4]];
      if (count[{std::min(a, b), std::max(a, b)}] != 1) continue;
      if (!next.emplace(a, b).second)
        throw std::runtime_error("two boundary loops touch at node " + std::to_string(a));
    }
  std::vector<std::vector<unsigned>> loops;
  while (!next.empty()) {
    std::vector<unsigned> loop;
    unsigned n = next.begin()->first;  // the smallest node left
    while (true) {
      const auto it = next.find(n);
      if (it == next.end()) break;
      loop.push_back(n);
      n = it->second;
      next.erase(it);
    }
    if (n != loop.front()) throw std::runtime_error("an open boundary at node " + std::to_string(n));
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::array<long, 2> first_crossing(const std::vector<Point2>& loop) {
  const std::size_t n = loop.size();
  auto orient = [](const Point2& a, const Point2& b, const Point2& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // they share point 0
      const Point2& a = loop[i];
      const Point2& b = loop[(i + 1) % n];
      const Point2& c = loop[j];
      const Point2& d = loop[(j + 1) % n];
      const double d1 = orient(a, b, c), d2 = orient(a, b, d), d3 = orient(c, d, a), d4 = orient(c, d, b);
      if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
        return {static_cast<long>(i), static_cast<long>(j)};
    }
  return {-1, -1};
}

std::vector<double> boundary_thickness(const std::vector<Point2>& loop) {
  const std::size_t n = loop.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> edge(n, inf), vertex(n, inf);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = loop[i];
    const Point2& b = loop[(i + 1) % n];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (!(len > 0.0)) continue;
    const Point2 m{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
    const Point2 d{-(b[1] - a[1]) / len, (b[0] - a[0]) / len};  // inward: the region is on the left
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Point2& p = loop[j];
      const Point2& q = loop[(j + 1) % n];
      // m + t d = p + u (q − p), t > 0, u in [0, 1].
      const double ex = q[0] - p[0], ey = q[1] - p[1];
      const double den = d[0] * ey - d[1] * ex;
      if (std::abs(den) < 1e-300) continue;
      const double wx = p[0] - m[0], wy = p[1] - m[1];
      const double t = (wx * ey - wy * ex) / den;
      const double u = (wx * d[1] - wy * d[0]) / den;
      if (t > 1e-12 * len && u >= 0.0 && u <= 1.0) edge[i] = std::min(edge[i], t);
    }
  }
  for (std::size_t i = 0; i < n; ++i) vertex[i] = std::min(edge[i], edge[(i + n - 1) % n]);
  return vertex;
}

}  // namespace cs::fem
