#include "cs/mat/material_params.hpp"

#include <cmath>

namespace cs::mat {

double MaterialParams::longitudinal_wave_speed() const {
  return std::sqrt((bulk_modulus() + 4.0 * shear_modulus / 3.0) / rho0);
}

}  // namespace cs::mat
