// Materials defined in a deck: `[materials.NAME]` tables with the material
// library's parameter set, used by name like a library entry (`material =
// "NAME"` in [particle] or [substrate]). Keys and units (defaults in
// parentheses; every value strictly validated, errors at file:line:key):
//
//   density                  kg/m^3                  reference density ρ0
//   shear_modulus            Pa                      G, with eos_c0; or
//   youngs_modulus,          Pa, –                   E and ν: G = E/(2(1 + ν)) and
//     poisson_ratio                                  c0 = sqrt(K/ρ0), K = E/(3(1 − 2ν))
//   specific_heat            J/(kg K)                c_p
//   reference_temperature    K (300 K)               T0 of the JC homologous temperature
//   melting_temperature      K                       Tm
//   taylor_quinney           – (0.9)                 heat fraction of plastic work; 0: none
//   jc_A, jc_B               Pa (B: 0)               Johnson–Cook yield and hardening
//   jc_n, jc_C, jc_m         – (1, 0, 1)             exponents and rate coefficient
//   jc_reference_strain_rate 1/s (1/s)               ε̇0
//   damage_d1 … damage_d5    – (no failure)          JC failure strain
//   eos_c0                   m/s                     Mie–Grüneisen bulk speed
//   eos_S, eos_gamma0        – (0, 0)                Us–up slope and Γ: 0, 0 is a linear EOS
//   source                   text ("deck FILE")      where the numbers come from
//
// Linear hardening is jc_n = 1, jc_C = 0 with taylor_quinney = 0 (no
// heating). A name may not shadow a library entry.
#pragma once

#include "cs/deck/deck_reader.hpp"
#include "cs/mat/material_params.hpp"

#include <string>
#include <vector>

namespace cs::deck {

struct Case;

/// The deck's [materials] tables (none: empty).
std::vector<mat::MaterialParams> read_deck_materials(const DeckReader& root);

/// The case's deck material `name`, or null when the deck defines none of that name.
const mat::MaterialParams* deck_material(const Case& c, const std::string& name);

/// The material `name` of a case: one of its deck materials, or the library's.
const mat::MaterialParams& case_material(const Case& c, const std::string& name);

}  // namespace cs::deck
