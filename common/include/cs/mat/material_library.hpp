// Named material parameter sets, each with its literature source.
#pragma once

#include "cs/mat/material_params.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cs::mat {

/// The set called `name`; throws std::out_of_range listing the known names.
const MaterialParams& find_material(std::string_view name);

/// True when `name` is in the library.
bool has_material(std::string_view name);

/// All names, in library order.
std::vector<std::string> material_names();

}  // namespace cs::mat
