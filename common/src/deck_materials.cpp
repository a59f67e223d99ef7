// [materials.NAME] tables (see deck_materials.hpp).
#include "cs/deck/deck_materials.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/mat/material_library.hpp"

#include <cmath>

namespace cs::deck {

namespace {

/// JC failure strains of "no failure": εf = d1 = 1000 (the library's convention).
constexpr double kNoFailureStrain = 1.0e3;

mat::MaterialParams read_one(const DeckReader& r, const std::string& name) {
  mat::MaterialParams m;
  m.name = name;
  m.source = r.string_or("source", "deck " + r.file().string());
  m.rho0 = r.quantity("density", Dimension::density);
  r.require("density", m.rho0 >= 1.0 && m.rho0 <= 1e5,
            "density must lie in [1, 1e5] kg/m^3 (solids: about 500-23000)");

  const bool by_G = r.has("shear_modulus");
  const bool by_E = r.has("youngs_modulus") || r.has("poisson_ratio");
  if (by_G == by_E)
    r.require(by_G ? "youngs_modulus" : "shear_modulus", false,
              "give shear_modulus (with eos_c0) or youngs_modulus and poisson_ratio, one of the two");
  if (by_G) {
    m.shear_modulus = r.quantity("shear_modulus", Dimension::stress);
    r.require("shear_modulus", m.shear_modulus > 0.0 && m.shear_modulus <= 1e13,
              "shear_modulus must lie in (0, 1e13] Pa");
    m.eos.c0 = r.quantity("eos_c0", Dimension::velocity);
  } else {
    const double E = r.quantity("youngs_modulus", Dimension::stress);
    const double nu = r.quantity("poisson_ratio", Dimension::dimensionless);
    r.require("youngs_modulus", E > 0.0 && E <= 1e13, "youngs_modulus must lie in (0, 1e13] Pa");
    r.require("poisson_ratio", nu > -1.0 && nu < 0.5, "poisson_ratio must lie in (-1, 0.5)");
    r.require("eos_c0", !r.has("eos_c0"),
              "eos_c0 follows from youngs_modulus and poisson_ratio (c0 = sqrt(K/rho0)); give "
              "shear_modulus instead to set it");
    m.shear_modulus = E / (2.0 * (1.0 + nu));
    m.eos.c0 = std::sqrt(E / (3.0 * (1.0 - 2.0 * nu)) / m.rho0);
  }
  r.require("eos_c0", m.eos.c0 > 0.0, "eos_c0 must be > 0");
  m.eos.S = r.quantity_or("eos_S", Dimension::dimensionless, 0.0);
  m.eos.gamma0 = r.quantity_or("eos_gamma0", Dimension::dimensionless, 0.0);
  r.require("eos_S", m.eos.S >= 0.0 && m.eos.S < 10.0, "eos_S must lie in [0, 10)");
  // p = A / (1 - Γ0 η / 2) on the Hugoniot (hugoniot.cpp): with Γ0 >= 4 it has
  // no state up to ρ/ρ0 = 1.5, the compression the fits are checked to.
  r.require("eos_gamma0", m.eos.gamma0 >= 0.0 && m.eos.gamma0 < 4.0,
            "eos_gamma0 must lie in [0, 4) (metals: about 1.5-2.5)");

  m.specific_heat = r.quantity("specific_heat", Dimension::specific_heat);
  r.require("specific_heat", m.specific_heat >= 10.0 && m.specific_heat <= 1e5,
            "specific_heat must lie in [10, 1e5] J/(kg K) (metals: about 100-1000)");
  m.T_ref = r.quantity_or("reference_temperature", Dimension::temperature, 300.0);
  r.require("reference_temperature", m.T_ref > 0.0 && m.T_ref <= 1e4,
            "reference_temperature must lie in (0, 1e4] K");
  m.T_melt = r.quantity("melting_temperature", Dimension::temperature);
  r.require("melting_temperature", m.T_melt > m.T_ref,
            "melting_temperature must be above reference_temperature");
  m.taylor_quinney = r.quantity_or("taylor_quinney", Dimension::dimensionless, 0.9);
  r.require("taylor_quinney", m.taylor_quinney >= 0.0 && m.taylor_quinney <= 1.0,
            "taylor_quinney must lie in [0, 1]");
  m.thermal_conductivity =
      r.quantity_or("thermal_conductivity", Dimension::thermal_conductivity, 0.0);
  r.require("thermal_conductivity", m.thermal_conductivity >= 0.0 && m.thermal_conductivity <= 1e4,
            "thermal_conductivity must lie in [0, 1e4] W/(m K) (diamond: about 2200)");

  m.jc.A = r.quantity("jc_A", Dimension::stress);
  r.require("jc_A", m.jc.A > 0.0 && m.jc.A <= 1e11, "jc_A (the yield stress) must lie in (0, 1e11] Pa");
  m.jc.B = r.quantity_or("jc_B", Dimension::stress, 0.0);
  r.require("jc_B", m.jc.B >= 0.0, "jc_B must be >= 0");
  m.jc.n = r.quantity_or("jc_n", Dimension::dimensionless, 1.0);
  r.require("jc_n", m.jc.n > 0.0, "jc_n must be > 0");
  m.jc.C = r.quantity_or("jc_C", Dimension::dimensionless, 0.0);
  r.require("jc_C", m.jc.C >= 0.0, "jc_C must be >= 0");
  m.jc.m = r.quantity_or("jc_m", Dimension::dimensionless, 1.0);
  r.require("jc_m", m.jc.m > 0.0, "jc_m must be > 0");
  m.jc.eps_dot0 = r.quantity_or("jc_reference_strain_rate", Dimension::rate, 1.0);
  r.require("jc_reference_strain_rate", m.jc.eps_dot0 > 0.0,
            "jc_reference_strain_rate must be > 0");

  const bool damage = r.has("damage_d1") || r.has("damage_d2") || r.has("damage_d3") ||
                      r.has("damage_d4") || r.has("damage_d5");
  m.damage.d1 = r.quantity_or("damage_d1", Dimension::dimensionless, damage ? 0.0 : kNoFailureStrain);
  m.damage.d2 = r.quantity_or("damage_d2", Dimension::dimensionless, 0.0);
  m.damage.d3 = r.quantity_or("damage_d3", Dimension::dimensionless, 0.0);
  m.damage.d4 = r.quantity_or("damage_d4", Dimension::dimensionless, 0.0);
  m.damage.d5 = r.quantity_or("damage_d5", Dimension::dimensionless, 0.0);
  r.require(damage ? "damage_d1" : "density", m.damage.d1 + m.damage.d2 > 0.0,
            "damage_d1 + damage_d2 (the failure strain at zero triaxiality) must be > 0");
  r.finish();
  return m;
}

}  // namespace

std::vector<mat::MaterialParams> read_deck_materials(const DeckReader& root) {
  std::vector<mat::MaterialParams> out;
  const auto materials = root.table("materials");
  if (!materials) return out;
  for (const std::string& name : materials->keys()) {
    const auto t = materials->table(name);  // throws, located, when not a table
    materials->require(name, !mat::has_material(name),
                       "'" + name + "' is a library material; give the deck's one another name");
    out.push_back(read_one(*t, name));
  }
  return out;
}

const mat::MaterialParams* deck_material(const Case& c, const std::string& name) {
  for (const auto& m : c.materials)
    if (m.name == name) return &m;
  return nullptr;
}

const mat::MaterialParams& case_material(const Case& c, const std::string& name) {
  const mat::MaterialParams* m = deck_material(c, name);
  return m ? *m : mat::find_material(name);
}

}  // namespace cs::deck
