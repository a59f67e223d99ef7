// Output of the explicit solver: the element frames that deal.II's DataOut
// writes (mesh_io.cpp), and the live nodes as the material points of the
// outcome layer (cs/impact/material_points.hpp) and as point frames.
#include "solver_state.hpp"

#include "cs/impact/material_point_frames.hpp"

#include <algorithm>
#include <cmath>

namespace cs::fem {

std::vector<long> ExplicitSolver::Impl::live_node_index() const {
  std::vector<long> index(n_nodes, -1);
  for (std::size_t i = 0, k = 0; i < n_nodes; ++i)
    if (!orphan[i]) index[i] = static_cast<long>(k++);
  return index;
}

void ExplicitSolver::write_frame(const std::filesystem::path& dir) {
  const Impl& m = *impl_;
  std::vector<internal::CellField> f(7);
  const char* names[7] = {"pressure", "von_mises", "eqps", "temperature", "damage", "body", "eroded"};
  for (int k = 0; k < 7; ++k) {
    f[k].name = names[k];
    f[k].values.assign(m.n_el, 0.0);
  }
  for (std::size_t e = 0; e < m.n_el; ++e) {
    for (int q = 0; q < 4; ++q) {
      const mat::PointState& s = m.state[4 * e + q];
      f[0].values[e] += 0.25 * s.p;
      f[1].values[e] += 0.25 * mat::von_mises(s.s);
      f[2].values[e] += 0.25 * s.eqps;
      f[3].values[e] += 0.25 * s.T;
      f[4].values[e] += 0.25 * s.damage;
    }
    f[5].values[e] = m.el_body[e];
    f[6].values[e] = m.eroded[e];
  }
  impl_->mesh_io.write_frame(dir, m.clock.t, m.x, m.v, f);
}

impact::MaterialPoints ExplicitSolver::material_points() const {
  const Impl& m = *impl_;
  // The live nodes (orphans of erosion left out), in node order. T and εp at
  // a node: the maximum over the quadrature points of its live elements, so
  // that the maximum over the nodes is the one over the material points.
  const std::vector<long> index = m.live_node_index();
  impact::MaterialPoints p;
  p.resize(static_cast<std::size_t>(std::count(m.orphan.begin(), m.orphan.end(), 0)));
  const internal::FlatMesh& mesh = m.mesh_io.mesh();
  for (std::size_t i = 0; i < m.n_nodes; ++i) {
    if (index[i] < 0) continue;
    const auto k = static_cast<std::size_t>(index[i]);
    p.x[k] = m.x[i][0], p.y[k] = m.x[i][1];
    p.x0[k] = mesh.x[i][0], p.y0[k] = mesh.x[i][1];
    p.body[k] = m.node_body[i];
  }
  for (std::size_t e = 0; e < m.n_el; ++e) {
    if (m.eroded[e]) continue;
    double T = 0.0, eqps = 0.0;
    for (int q = 0; q < 4; ++q) {
      T = std::max(T, m.state[4 * e + q].T);
      eqps = std::max(eqps, m.state[4 * e + q].eqps);
    }
    for (unsigned node : m.conn[e]) {
      const auto k = static_cast<std::size_t>(index[node]);
      p.temperature[k] = std::max(p.temperature[k], T);
      p.eqps[k] = std::max(p.eqps[k], eqps);
    }
    // The longest edge of a live particle element: linked by it, the
    // particle's mesh is connected (the splat cluster is the particle's).
    if (m.el_body[e] != 0) continue;
    for (int c = 0; c < 4; ++c) {
      const auto& a = m.x[m.conn[e][c]];
      const auto& b = m.x[m.conn[e][(c + 1) % 4]];
      p.link_length = std::max(p.link_length, std::hypot(b[0] - a[0], b[1] - a[1]) * (1.0 + 1e-12));
    }
  }
  return p;
}

void ExplicitSolver::write_point_frame(io::PointFrameWriter& writer) const {
  const Impl& m = *impl_;
  const impact::MaterialPoints pts = material_points();
  impact::FrameContent frame = impact::frame_content(pts);
  // Besides the material points: the nodal velocity, and damage and pressure
  // averaged over each node's live elements (equal weights).
  const std::size_t n = pts.size();
  const std::vector<long> index = m.live_node_index();
  io::PointField velocity{"velocity", 3, std::vector<double>(3 * n, 0.0), false};
  io::PointField damage{"damage", 1, std::vector<double>(n, 0.0), false};
  io::PointField pressure{"pressure", 1, std::vector<double>(n, 0.0), false};
  std::vector<double> count(n, 0.0);
  for (std::size_t e = 0; e < m.n_el; ++e) {
    if (m.eroded[e]) continue;
    double d = 0.0, pr = 0.0;
    for (int q = 0; q < 4; ++q) d += 0.25 * m.state[4 * e + q].damage, pr += 0.25 * m.state[4 * e + q].p;
    for (unsigned node : m.conn[e]) {
      const auto k = static_cast<std::size_t>(index[node]);
      damage.values[k] += d, pressure.values[k] += pr, count[k] += 1.0;
    }
  }
  for (std::size_t i = 0; i < m.n_nodes; ++i) {
    if (index[i] < 0) continue;
    const auto k = static_cast<std::size_t>(index[i]);
    velocity.values[3 * k] = m.v[i][0], velocity.values[3 * k + 1] = m.v[i][1];
    const double w = count[k] > 0.0 ? 1.0 / count[k] : 0.0;
    damage.values[k] *= w, pressure.values[k] *= w;
  }
  for (auto* f : {&velocity, &damage, &pressure}) frame.fields.push_back(std::move(*f));
  writer.write(m.clock.t, frame.position, frame.fields, frame.attributes);
}

}  // namespace cs::fem
