// The verification problems of the FEM reference: rectangular blocks in place
// of the deck's particle-on-substrate mesh, with the boundary conditions of a
// bar (uniaxial strain, a driven end). Only the tests build them
// (tests/unit/fem_mesh_test.cpp, tests/verification/fem_wave_speed_test.cpp,
// tests/verification/fem_planar_impact_test.cpp), so they are kept out of
// Problem, which describes a deck's impact. Like explicit_solver.hpp this
// header is deal.II-free.
//
//   const fem::BlockProblem bar = fem::BlockProblem(al)
//                                     .elastic()
//                                     .block({0.0, 0.0, L, h, 200, 1, 0, 0.0, 0.0})
//                                     .uniaxial_strain()
//                                     .drive_left_end(1.0);
//   fem::ExplicitSolver s(bar);
#pragma once

#include "cs/fem/explicit_solver.hpp"

#include <functional>
#include <vector>

namespace cs::fem {

/// A structured rectangle [x0, x1] × [y0, y1] of nx × ny elements belonging
/// to `body`, moving initially with (vx, vy).
struct Block {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  int nx = 1, ny = 1;
  int body = 0;
  double vx = 0.0, vy = 0.0;
};

/// The block mesh and its boundary conditions.
struct BlockLayout {
  std::vector<Block> blocks;     ///< blocks do not share nodes
  bool uniaxial_x = false;       ///< v_y = 0 on every node (uniaxial strain along x)
  bool drive_left = false;       ///< nodes at the smallest x move with v_x = drive_velocity
  double drive_velocity = 0.0;   ///< [m/s]
  /// Initial temperature T(x, y) [K] at each Gauss point; empty: the body's.
  std::function<double(double, double)> temperature;
};

/// Builds a verification problem: both bodies of one material, plane strain,
/// the [fem] defaults, then blocks and boundary conditions one call at a time.
class BlockProblem {
public:
  /// Both bodies (0 = flyer, 1 = target) of `material` at `temperature` [K].
  explicit BlockProblem(const mat::MaterialParams& material, double temperature = 300.0);

  BlockProblem& block(const Block& b);         ///< adds a block
  BlockProblem& uniaxial_strain();             ///< v_y = 0 on every node
  BlockProblem& drive_left_end(double v_x);    ///< the nodes at the smallest x move with v_x [m/s]
  BlockProblem& elastic();                     ///< plasticity off
  BlockProblem& axisymmetric();                ///< x = r, y = z (rings about x = 0)
  BlockProblem& heat_conduction();             ///< conduct heat with the material's k
  /// The initial temperature field T(x, y) [K] (heat conduction checks).
  BlockProblem& temperature_field(std::function<double(double, double)> T);
  BlockProblem& threads(int n);                ///< OpenMP threads, 0 = default

  const Problem& problem() const { return problem_; }
  const BlockLayout& layout() const { return layout_; }

private:
  Problem problem_;
  BlockLayout layout_;
};

}  // namespace cs::fem
