// The remap of a body's state onto a new mesh (cs/fem/field_transfer.hpp).
#include "cs/fem/field_transfer.hpp"

#include "cs/fem/rezone.hpp"
#include "q1_element.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cs::fem {

namespace {

std::array<Point2, 4> vertices(const RemapMesh& m, std::size_t c) {
  return {m.x[m.cells[c][0]], m.x[m.cells[c][1]], m.x[m.cells[c][2]], m.x[m.cells[c][3]]};
}

/// The cell's boundary counter-clockwise (lexicographic 0 → 1 → 3 → 2).
std::vector<Point2> polygon(const std::array<Point2, 4>& v) { return {v[0], v[1], v[3], v[2]}; }

std::array<double, 4> box_of(const std::array<Point2, 4>& v) {
  std::array<double, 4> b{v[0][0], v[0][1], v[0][0], v[0][1]};
  for (const auto& p : v) b = {std::min(b[0], p[0]), std::min(b[1], p[1]), std::max(b[2], p[0]), std::max(b[3], p[1])};
  return b;
}

double typical_size(const RemapMesh& m) {
  double s = 0.0;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const auto b = box_of(vertices(m, c));
    s += std::max(b[2] - b[0], b[3] - b[1]);
  }
  return m.cells.empty() ? 1.0 : s / static_cast<double>(m.cells.size());
}

/// One old cell's linear reconstruction of every point field.
struct Reconstruction {
  double mass = 0.0, volume = 0.0;
  Point2 centroid{0.0, 0.0};
  std::vector<double> mean, gx, gy, lo, hi;  // per field
};

Reconstruction reconstruct(const RemapMesh& m, const RemapFields& f, std::size_t c, bool axi) {
  Reconstruction r;
  const CellPoints P = cell_points(m, c, axi);
  const int nf = f.n_point;
  r.mass = f.cell_mass[c];
  for (int q = 0; q < 4; ++q) r.volume += P.dV[q];
  for (int q = 0; q < 4; ++q)
    for (int d = 0; d < 2; ++d) r.centroid[d] += P.dV[q] * P.x[q][d] / r.volume;
  // Least squares through the Gauss points, weighted by their volumes.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int q = 0; q < 4; ++q) {
    const double dx = P.x[q][0] - r.centroid[0], dy = P.x[q][1] - r.centroid[1];
    sxx += P.dV[q] * dx * dx, sxy += P.dV[q] * dx * dy, syy += P.dV[q] * dy * dy;
  }
  const double det = sxx * syy - sxy * sxy;
  // A crushed cell's Gauss points lie nearly on a line: no gradient then.
  const bool has_gradient = det > 1e-8 * (sxx + syy) * (sxx + syy);
  const auto v = vertices(m, c);
  const bool well_shaped = shape_quality(v) > 0.3;
  r.mean.assign(nf, 0.0), r.gx.assign(nf, 0.0), r.gy.assign(nf, 0.0), r.lo.assign(nf, 0.0), r.hi.assign(nf, 0.0);
  for (int k = 0; k < nf; ++k) {
    const auto phi = [&](int q) { return f.point[(4 * c + q) * nf + k]; };
    // The mean with the points' own masses, so that Σ m_q φ_q is what the
    // cell hands on (about the volume centroid, ∫ ρ̄ g·(x − x_c) dV = 0).
    double mean = 0.0;
    if (f.point_mass.empty()) {
      for (int q = 0; q < 4; ++q) mean += P.dV[q] * phi(q) / r.volume;
    } else {
      double mass = 0.0;
      for (int q = 0; q < 4; ++q) mass += f.point_mass[4 * c + q], mean += f.point_mass[4 * c + q] * phi(q);
      mean /= mass;
    }
    double bx = 0.0, by = 0.0;
    for (int q = 0; q < 4; ++q) {
      const double dx = P.x[q][0] - r.centroid[0], dy = P.x[q][1] - r.centroid[1];
      bx += P.dV[q] * dx * (phi(q) - mean), by += P.dV[q] * dy * (phi(q) - mean);
    }
    double gx = has_gradient ? (syy * bx - sxy * by) / det : 0.0;
    double gy = has_gradient ? (-sxy * bx + sxx * by) / det : 0.0;
    // The range a new point may take: the Gauss values, and where the cell
    // is well shaped its linear field at its vertices (so that a linear
    // field is carried exactly up to the boundary); a crushed cell's
    // gradient is too uncertain to extrapolate.
    double lo = mean, hi = mean;
    for (int q = 0; q < 4; ++q) lo = std::min(lo, phi(q)), hi = std::max(hi, phi(q));
    double vlo = mean;
    for (const auto& p : v) vlo = std::min(vlo, mean + gx * (p[0] - r.centroid[0]) + gy * (p[1] - r.centroid[1]));
    if (f.nonnegative[k] && vlo < 0.0 && mean >= 0.0) {  // keep the reconstruction ≥ 0 in the cell
      const double a = mean > 0.0 ? mean / (mean - vlo) : 0.0;
      gx *= a, gy *= a;
    }
    if (well_shaped)
      for (const auto& p : v) {
        const double pv = mean + gx * (p[0] - r.centroid[0]) + gy * (p[1] - r.centroid[1]);
        lo = std::min(lo, pv), hi = std::max(hi, pv);
      }
    if (f.nonnegative[k]) lo = std::max(lo, 0.0);
    r.mean[k] = mean, r.gx[k] = gx, r.gy[k] = gy, r.lo[k] = lo, r.hi[k] = hi;
  }
  return r;
}

}  // namespace

CellPoints cell_points(const RemapMesh& m, std::size_t c, bool axi) {
  double ex[4], ey[4];
  for (int k = 0; k < 4; ++k) ex[k] = m.x[m.cells[c][k]][0], ey[k] = m.x[m.cells[c][k]][1];
  const internal::ElementGeometry g = internal::element_geometry(ex, ey, axi);
  CellPoints P;
  for (int q = 0; q < 4; ++q) {
    P.x[q] = {0.0, 0.0};
    for (int a = 0; a < 4; ++a) P.x[q][0] += internal::q1.N[q][a] * ex[a], P.x[q][1] += internal::q1.N[q][a] * ey[a];
    P.dV[q] = g.dV[q];
  }
  return P;
}

PointLocator::PointLocator(const RemapMesh& mesh, double size)
    : mesh_(mesh), size_(size), bins_([&] {
        std::vector<std::array<double, 4>> boxes(mesh.cells.size());
        for (std::size_t c = 0; c < mesh.cells.size(); ++c) boxes[c] = box_of(vertices(mesh, c));
        return boxes;
      }(), size) {}

void PointLocator::cells_meeting(const std::array<double, 4>& box, std::vector<std::size_t>& out) const {
  bins_.query(box, out);
}

namespace {

/// Barycentric weights of p in the triangle (a, b, c), or false if p lies outside.
bool in_triangle(const Point2& a, const Point2& b, const Point2& c, const Point2& p, std::array<double, 3>& w) {
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (!(std::abs(det) > 0.0)) return false;
  w[1] = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / det;
  w[2] = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / det;
  w[0] = 1.0 - w[1] - w[2];
  constexpr double tol = -1e-9;
  return w[0] >= tol && w[1] >= tol && w[2] >= tol;
}

}  // namespace

bool PointLocator::locate(const Point2& p, std::size_t& cell, std::array<double, 4>& weights, double& outside) const {
  constexpr double tol = 1e-9;
  outside = 0.0;
  bins_.query({p[0], p[1], p[0], p[1]}, candidates_);
  for (std::size_t c : candidates_) {
    const auto v = vertices(mesh_, c);
    double a, b;
    if (q1_inverse_map(v, p, a, b) && std::abs(a) <= 1.0 + tol && std::abs(b) <= 1.0 + tol) {
      cell = c, weights = q1_shape(std::clamp(a, -1.0, 1.0), std::clamp(b, -1.0, 1.0));
      return true;
    }
  }
  // A folded cell: the halves on either diagonal (0–3 and 1–2, lexicographic).
  for (std::size_t c : candidates_) {
    const auto v = vertices(mesh_, c);
    constexpr int halves[4][3] = {{0, 1, 3}, {0, 3, 2}, {0, 1, 2}, {1, 3, 2}};
    for (const auto& t : halves) {
      std::array<double, 3> w;
      if (!in_triangle(v[t[0]], v[t[1]], v[t[2]], p, w)) continue;
      cell = c, weights = {0.0, 0.0, 0.0, 0.0};
      for (int k = 0; k < 3; ++k) weights[t[k]] = w[k];
      return true;
    }
  }
  // Outside every cell: the nearest point of the nearest cell's boundary.
  double best = std::numeric_limits<double>::max();
  for (double reach = size_; reach <= 8.0 * size_ && best == std::numeric_limits<double>::max(); reach *= 2.0) {
    bins_.query({p[0] - reach, p[1] - reach, p[0] + reach, p[1] + reach}, candidates_);
    for (std::size_t c : candidates_) {
      const auto v = vertices(mesh_, c);
      constexpr int edges[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
      for (const auto& e : edges) {
        const Point2& a = v[e[0]];
        const Point2& b = v[e[1]];
        const double lx = b[0] - a[0], ly = b[1] - a[1], l2 = lx * lx + ly * ly;
        const double t = l2 > 0.0 ? std::clamp(((p[0] - a[0]) * lx + (p[1] - a[1]) * ly) / l2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(a[0] + t * lx - p[0], a[1] + t * ly - p[1]);
        if (d < best) {
          best = d, cell = c, weights = {0.0, 0.0, 0.0, 0.0};
          weights[e[0]] = 1.0 - t, weights[e[1]] = t;
        }
      }
    }
  }
  if (best == std::numeric_limits<double>::max()) return false;
  outside = best;
  return true;
}

RemapFields remap_fields(const RemapMesh& from, const RemapFields& ff, const RemapMesh& to, bool axi,
                         RemapReport* report) {
  const int nf = ff.n_point, nn = ff.n_node;
  RemapReport rep;
  std::vector<Reconstruction> old(from.cells.size());
  for (std::size_t c = 0; c < from.cells.size(); ++c) {
    old[c] = reconstruct(from, ff, c, axi);
    rep.mass_before += ff.cell_mass[c];
  }
  const double size = typical_size(from);
  const PointLocator locator(from, size);

  RemapFields out;
  out.n_point = nf, out.n_node = nn, out.nonnegative = ff.nonnegative;
  out.point.assign(4 * to.cells.size() * static_cast<std::size_t>(nf), 0.0);
  out.node.assign(to.x.size() * static_cast<std::size_t>(nn), 0.0);
  out.cell_mass.assign(to.cells.size(), 0.0);

  // Cells: the overlaps' mass and Σ ρ̄ ∫ φ, then the Gauss points.
  std::vector<std::size_t> cand;
  std::vector<double> integral(nf), gx(nf), gy(nf), lo(nf), hi(nf);
  for (std::size_t c = 0; c < to.cells.size(); ++c) {
    const auto v = vertices(to, c);
    const std::vector<Point2> clip = polygon(v);
    locator.cells_meeting(box_of(v), cand);
    double mass = 0.0;
    std::fill(integral.begin(), integral.end(), 0.0);
    std::fill(gx.begin(), gx.end(), 0.0), std::fill(gy.begin(), gy.end(), 0.0);
    std::fill(lo.begin(), lo.end(), std::numeric_limits<double>::max());
    std::fill(hi.begin(), hi.end(), -std::numeric_limits<double>::max());
    for (std::size_t o : cand) {
      const std::vector<Point2> piece = clip_to_convex(polygon(vertices(from, o)), clip);
      if (piece.size() < 3) continue;
      const PolygonMoments pm = polygon_moments(piece.data(), piece.size(), axi);
      if (!(pm.volume > 0.0)) continue;
      const Reconstruction& r = old[o];
      const double rho = r.mass / r.volume;
      const double dm = rho * pm.volume;
      mass += dm;
      for (int k = 0; k < nf; ++k) {
        integral[k] += rho * (r.mean[k] * pm.volume + r.gx[k] * (pm.mx - r.centroid[0] * pm.volume) +
                              r.gy[k] * (pm.my - r.centroid[1] * pm.volume));
        gx[k] += dm * r.gx[k], gy[k] += dm * r.gy[k];
        lo[k] = std::min(lo[k], r.lo[k]), hi[k] = std::max(hi[k], r.hi[k]);
      }
    }
    if (!(mass > 0.0))
      throw std::runtime_error("remap: new cell " + std::to_string(c) + " overlaps no old cell");
    out.cell_mass[c] = mass;
    rep.mass_overlapped += mass;
    const CellPoints P = cell_points(to, c, axi);
    double volume = 0.0;
    Point2 centroid{0.0, 0.0};
    for (int q = 0; q < 4; ++q) volume += P.dV[q];
    for (int q = 0; q < 4; ++q)
      for (int d = 0; d < 2; ++d) centroid[d] += P.dV[q] * P.x[q][d] / volume;
    for (int k = 0; k < nf; ++k) {
      const double mean = integral[k] / mass;
      const double ax = gx[k] / mass, ay = gy[k] / mass;
      double alpha = 1.0;  // Barth–Jespersen: the points stay in [lo, hi]
      for (int q = 0; q < 4; ++q) {
        const double d = ax * (P.x[q][0] - centroid[0]) + ay * (P.x[q][1] - centroid[1]);
        if (mean + d > hi[k] && d > 0.0) alpha = std::min(alpha, std::max(0.0, hi[k] - mean) / d);
        if (mean + d < lo[k] && d < 0.0) alpha = std::min(alpha, std::min(0.0, lo[k] - mean) / d);
      }
      if (alpha < 1.0) ++rep.limited_points;
      for (int q = 0; q < 4; ++q)
        out.point[(4 * c + q) * nf + k] =
            mean + alpha * (ax * (P.x[q][0] - centroid[0]) + ay * (P.x[q][1] - centroid[1]));
    }
  }
  // The mass outside one of the two boundaries, given back to the body.
  const double scale = rep.mass_before / rep.mass_overlapped;
  for (double& m : out.cell_mass) m *= scale;

  // Nodes: the old Q1 field at the new node.
  for (std::size_t n = 0; n < to.x.size(); ++n) {
    std::size_t c = 0;
    std::array<double, 4> N{};
    double outside = 0.0;
    if (!locator.locate(to.x[n], c, N, outside))
      throw std::runtime_error("remap: new node " + std::to_string(n) + " lies far from the old mesh");
    if (outside > 0.0) ++rep.nodes_outside, rep.max_outside = std::max(rep.max_outside, outside);
    for (int k = 0; k < nn; ++k) {
      double s = 0.0;
      for (int a = 0; a < 4; ++a) s += N[a] * ff.node[from.cells[c][a] * static_cast<std::size_t>(nn) + k];
      out.node[n * static_cast<std::size_t>(nn) + k] = s;
    }
  }
  if (report) *report = rep;
  return out;
}

}  // namespace cs::fem
