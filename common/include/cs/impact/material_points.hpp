// The material points a solver hands to the outcome layer at the end of a run
// and writes into its frames (frames.h5): SPH particles, or the FEM
// reference's live nodes. One point stands for the material within
// half_size of its position (SPH: dx/2, the particle's cell; FEM nodes: 0,
// they lie on the boundary). The substrate's undeformed top surface is y = 0.
#pragma once

#include <cstddef>
#include <vector>

namespace cs::impact {

struct MaterialPoints {
  std::vector<double> x, y;    ///< position now [m] (x is the radius r in axisymmetry)
  std::vector<double> x0, y0;  ///< position before the impact [m]
  std::vector<double> half_size;  ///< [m]
  std::vector<int> body;          ///< body index (the deck's particle and substrate bodies)
  /// At FEM nodes the maxima over the node's live quadrature points, so that
  /// the maximum over the nodes is the maximum over the material points.
  std::vector<double> temperature, eqps;
  /// Two points of one body closer than this are connected (SPH: the kernel
  /// support 2h, beyond which particles exert no force on each other; FEM:
  /// the longest edge of a live element, so that a mesh is always connected).
  double link_length = 0.0;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &x0, &y0, &half_size, &temperature, &eqps}) v->assign(n, 0.0);
    body.assign(n, 0);
  }
};

}  // namespace cs::impact
