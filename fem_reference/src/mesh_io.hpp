// The deal.II side of the solver, behind a deal.II-free interface: mesh
// generation (Triangulation with bodies as material ids and contact surfaces
// as boundary ids), DoF numbering with FESystem(FE_Q(1), 2), and field frames
// through DataOut. The explicit element loop works on the flat arrays of
// FlatMesh, which mirror the triangulation's vertices and cells.
#pragma once

#include "cs/fem/block_problem.hpp"
#include "cs/fem/explicit_solver.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace cs::fem::internal {

/// Boundary ids given to the faces of the triangulation.
enum BoundaryId : unsigned {
  particle_surface = 1,   ///< contact surface of body 0
  substrate_surface = 2,  ///< contact surface of body 1 (its top in the impact mesh)
  substrate_base = 3,
  substrate_side = 4,
  symmetry_axis = 5,      ///< r = 0 in axisymmetry
  other = 6
};

struct FlatMesh {
  std::vector<std::array<double, 2>> x;           ///< vertex positions (= node ids)
  std::vector<std::array<unsigned, 4>> cells;     ///< deal.II lexicographic vertex order
  std::vector<int> cell_body;                     ///< material id: 0 particle, 1 substrate
  /// Boundary faces on the contact surface of each body, oriented so that the
  /// outward normal of segment (a, b) is (t_y, −t_x), t = (b − a)/|b − a|.
  std::array<std::vector<std::array<unsigned, 2>>, 2> segments;
  std::vector<unsigned> base_nodes, side_nodes, axis_nodes, left_nodes;
  std::vector<std::array<unsigned, 2>> dofs;      ///< DoF indices (x, y) per vertex
};

/// Where a cell of a new mesh came from (MeshIo::replace): the input cell,
/// and for each of its vertices k the input cell's vertex it is.
struct CellOrigin {
  std::size_t input = 0;
  std::array<int, 4> vertex{0, 1, 2, 3};
};

/// One named field per cell for a frame.
struct CellField {
  std::string name;
  std::vector<double> values;
};

class MeshIo {
public:
  /// The deck's impact mesh when `layout` has no blocks, else the blocks.
  MeshIo(const Problem& problem, const BlockLayout& layout);
  ~MeshIo();
  const FlatMesh& mesh() const;

  /// Moves the triangulation to `x`, writes frame `index` (frame_<index>.h5)
  /// with the nodal velocity and the cell fields, and rewrites frames.xdmf.
  void write_frame(const std::filesystem::path& dir, double time,
                   const std::vector<std::array<double, 2>>& x,
                   const std::vector<std::array<double, 2>>& v,
                   const std::vector<CellField>& fields);

  /// A new mesh (the remesh, src/remesh.cpp): `mesh` with x the nodes'
  /// reference positions, its cells in any order and rotation; the
  /// triangulation is built at x_now. mesh() is then `mesh` with the cells
  /// as deal.II orders them; the result says where each came from.
  std::vector<CellOrigin> replace(const FlatMesh& mesh, const std::vector<std::array<double, 2>>& x_now);

  /// Times of the frames written so far (run checkpoints).
  const std::vector<double>& frame_times() const;
  /// After a restart: the frames at `times` are kept, later frame files in
  /// dir are deleted, and the next frame's index lists the kept ones again.
  void resume_frames(const std::filesystem::path& dir, const std::vector<double>& times);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cs::fem::internal
