// A quadrilateral mesh of one body's region from its boundary, by gmsh
// (the one translation unit that includes gmsh.h is src/quad_mesher.cpp):
// the frontal-Delaunay triangulation (Mesh.Algorithm 6) to a size field,
// recombined into quadrilaterals by the blossom perfect matching (Remacle
// et al., Int. J. Numer. Meth. Engng 89 (2012) 1102; Mesh.RecombinationAlgorithm 1).
// The boundary's edges are kept as they are given (each a line of one
// element), so their number must be even for a triangulation's triangles to
// pair up. Where the matching still leaves a triangle (tried at three sizes),
// gmsh meshes at twice the size and splits every element
// (Mesh.SubdivisionAlgorithm 1), which halves the boundary's edges too.
#pragma once

#include "cs/fem/point2.hpp"

#include <array>
#include <functional>
#include <vector>

namespace cs::fem {

struct QuadMesherInput {
  /// The boundary: one closed loop, counter-clockwise, an even number of
  /// edges, each an edge of the mesh.
  std::vector<Point2> loop;
  /// A tag of each edge loop[i] → loop[i + 1] (the last closes the loop),
  /// carried to the two boundary edges of the mesh on it.
  std::vector<int> edge_tag;
  /// The element size wanted at (x, y) [m]: the sides of the mesh's
  /// quadrilaterals come out close to it.
  std::function<double(double, double)> size;
};

struct QuadMesh {
  std::vector<Point2> x;
  std::vector<std::array<unsigned, 4>> cells;  ///< deal.II lexicographic order, positive det J
  /// The boundary edges, each with the tag of the input edge it lies on
  /// (two per input edge when subdivided).
  std::vector<std::array<unsigned, 2>> boundary_edges;
  std::vector<int> boundary_tag;
  /// The mesh's node at loop[i].
  std::vector<unsigned> loop_nodes;
  bool subdivided = false;  ///< made by the subdivision (else by the matching)
};

/// Throws std::runtime_error with gmsh's message when gmsh fails.
QuadMesh mesh_quadrilaterals(const QuadMesherInput& in);

}  // namespace cs::fem
