// A point (x, y) of the FEM's plane, or (r, z) in axisymmetry: the one type
// of the deal.II-free geometry headers (contact_geometry.hpp, rezone.hpp).
#pragma once

#include <array>

namespace cs::fem {

using Point2 = std::array<double, 2>;

}  // namespace cs::fem
