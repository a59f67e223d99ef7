// What the FEM's global remeshes ([fem.experimental] remesh, src/remesh.cpp)
// did in a run: ExplicitSolver::remesh_summary().
#pragma once

#include <array>
#include <cstddef>

namespace cs::fem {

struct RemeshSummary {
  std::array<long long, 2> remeshes{};       ///< per body (0 particle, 1 substrate)
  std::array<std::size_t, 2> elements{};     ///< each body's elements after its last remesh
  /// The energy the transfers took out of the model, cumulative [J(/m)]: the
  /// ledger's `remap` sink (kinetic, internal and the penalty springs' energy
  /// before less after).
  double remap = 0.0;
  /// The largest share of a body's mass that lay outside one of the two
  /// boundaries and was given back by rescaling (field_transfer.hpp).
  double max_mass_rescale = 0.0;
  /// The largest relative change of a body's mass over a remesh (round-off).
  double max_mass_error = 0.0;
  /// The kinetic energy the restoration gave back to the new nodes
  /// ([fem.experimental] remesh_restore_kinetic), cumulative [J(/m)].
  double kinetic_restored = 0.0;
  long long limited_points = 0;  ///< Gauss-point fields the limiter cut, summed
  long long nodes_outside = 0;   ///< new nodes that lay outside the old mesh, summed
  double wall_seconds = 0.0;     ///< time spent remeshing (not a result: for the cost table)
};

}  // namespace cs::fem
