// What the FEM contact shows an observer of its passes, for diagnostics that
// drive the solver from outside (the contact audit, benchmarks/audit/
// contact_audit.hpp). An observer sees each loaded penalty pair as
// contact_forces() applies it and each pass's end; it changes no result.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace cs::fem {

/// One slave node's loaded penalty pair of a pass.
struct ContactPair {
  unsigned node = 0;
  bool at_vertex = false;  ///< in a concave vertex's wedge (the vertex at ξ = 0 or 1)
  unsigned a = 0, b = 0;   ///< the master face's nodes
  double xi = 0.0;         ///< where on the face
  double fn = 0.0;         ///< force on the slave along +n
  double nx = 0.0, ny = 0.0;
  double energy = 0.0;     ///< the spring's ½ ε g² A
  double gap = 0.0;        ///< the penalised gap (< 0)
  double penalty_length = 0.0;  ///< h of ε = f_s K/h
};

/// A pass's end: the nodes' positions now and at the step's start, the time,
/// and whether an erosion rebuilt the surfaces over this step.
struct ContactPassEnd {
  int pass = 0;  ///< 0: particle nodes as slaves, 1: substrate nodes
  const std::vector<std::array<double, 2>>* x_now = nullptr;
  const std::vector<std::array<double, 2>>* x_start = nullptr;
  double time = 0.0;
  bool after_erosion = false;
};

class ContactObserver {
public:
  virtual ~ContactObserver() = default;
  virtual void begin_pass(int pass, std::size_t n_nodes) = 0;
  virtual void pair(int pass, const ContactPair& p) = 0;
  virtual void end_pass(const ContactPassEnd& end) = 0;
};

}  // namespace cs::fem
