// The two 2D geometries of a case: plane strain (x, y per unit depth) and
// axisymmetric (x = r ≥ 0, y = z, bodies of revolution about the z axis).
// Its own header so that the solvers' particle and mesh types need not pull
// in the deck reader.
#pragma once

namespace cs::deck {

enum class Geometry { plane_strain, axisymmetric };

const char* to_string(Geometry g);

}  // namespace cs::deck
