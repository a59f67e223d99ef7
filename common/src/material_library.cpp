// The material library: name → parameters, each with its literature source.
#include "cs/mat/material_library.hpp"

#include <cmath>
#include <stdexcept>

namespace cs::mat {
namespace {

// Seed paper, Table 1 (Al powder on Al substrate; JC from its refs. [6, 14],
// EOS from ref. [24]). ε̇0 is not given there: 1 s⁻¹ (DESIGN.md).
MaterialParams aluminium_seed() {
  MaterialParams m;
  m.name = "aluminium-seed";
  m.source = "seed paper Table 1 (JC plasticity/damage refs. [6,14], Grüneisen EOS ref. [24]); "
             "eps_dot0 = 1/s by DESIGN.md; k of pure Al, Incropera et al. 2007 Table A.1";
  m.rho0 = 2710.0;
  m.shear_modulus = 27.0e9;
  m.specific_heat = 904.0;
  m.thermal_conductivity = 237.0;  // pure Al at 300 K (Incropera et al. 2007, Table A.1); not in the seed
  m.T_ref = 300.0;
  m.T_melt = 916.0;
  m.jc = {148.4e6, 345.5e6, 0.183, 0.001, 0.895, 1.0};
  m.damage = {0.071, 1.248, -1.142, 0.147, 1.0};
  m.eos = {5386.0, 1.339, 1.97};
  return m;
}

// OFHC copper. Flow stress and thermal data: Johnson & Cook (1983), Proc. 7th
// Int. Symp. Ballistics, Table 1; damage: Johnson & Cook (1985), Eng. Fract.
// Mech. 21:31, Table 2. EOS: Steinberg (1996), Equation of State and Strength
// Properties of Selected Materials, LLNL UCRL-MA-106439 (c0 = 3940 m/s,
// S = 1.489, Γ0 = 2.02); shear modulus 46 GPa (Johnson & Cook 1983).
MaterialParams copper_ofhc() {
  MaterialParams m;
  m.name = "copper-ofhc";
  m.source = "Johnson & Cook 1983 (JC flow), Johnson & Cook 1985 (damage), Steinberg 1996 (EOS), "
             "Incropera et al. 2007 Table A.1 (k)";
  m.rho0 = 8960.0;
  m.shear_modulus = 46.0e9;
  m.specific_heat = 383.0;
  m.thermal_conductivity = 401.0;  // pure Cu at 300 K (Incropera et al. 2007, Table A.1)
  m.T_ref = 300.0;
  m.T_melt = 1356.0;
  m.jc = {90.0e6, 292.0e6, 0.31, 0.025, 1.09, 1.0};
  m.damage = {0.54, 4.89, -3.03, 0.014, 1.12};
  m.eos = {3940.0, 1.489, 2.02};
  return m;
}

// Aluminium 6061-T6, a common cold-spray substrate. Flow stress: Lesuer (2000),
// LLNL UCRL-ID-138327 (A 324 MPa, B 114 MPa, n 0.42, C 0.002, m 1.34,
// Tm 925 K); damage: Johnson & Cook (1985), Table 2 (2024-T351 is the
// aluminium of that paper; 6061-T6 values from Lesuer 2000: d1 −0.77,
// d2 1.45, d3 −0.47, d4 0, d5 1.6); EOS: Steinberg (1996) (c0 5350 m/s,
// S 1.34, Γ0 2.0).
MaterialParams aluminium_6061_t6() {
  MaterialParams m;
  m.name = "aluminium-6061-t6";
  m.source = "Lesuer 2000 UCRL-ID-138327 (JC flow, damage), Steinberg 1996 (EOS), ASM Handbook "
             "vol. 2 (k)";
  m.rho0 = 2703.0;
  m.shear_modulus = 26.0e9;
  m.specific_heat = 885.0;
  m.thermal_conductivity = 167.0;  // 6061-T6 at 298 K (ASM Handbook vol. 2, 1990)
  m.T_ref = 294.0;
  m.T_melt = 925.0;
  m.jc = {324.0e6, 114.0e6, 0.42, 0.002, 1.34, 1.0};
  m.damage = {-0.77, 1.45, -0.47, 0.0, 1.6};
  m.eos = {5350.0, 1.34, 2.0};
  return m;
}

// 4340 steel (Rc 30). Johnson & Cook (1983) Table 1 (flow, thermal) and
// Johnson & Cook (1985) Table 2 (damage); EOS of iron/steel from Steinberg
// (1996) (c0 4569 m/s, S 1.49, Γ0 2.17); G = 77.5 GPa (Johnson & Cook 1983).
MaterialParams steel_4340() {
  MaterialParams m;
  m.name = "steel-4340";
  m.source = "Johnson & Cook 1983 (JC flow), Johnson & Cook 1985 (damage), Steinberg 1996 (EOS), "
             "ASM Handbook vol. 1 (k)";
  m.rho0 = 7830.0;
  m.shear_modulus = 77.5e9;
  m.specific_heat = 477.0;
  m.thermal_conductivity = 44.5;  // AISI 4340 at 300 K (ASM Handbook vol. 1, 1990)
  m.T_ref = 300.0;
  m.T_melt = 1793.0;
  m.jc = {792.0e6, 510.0e6, 0.26, 0.014, 1.03, 1.0};
  m.damage = {0.05, 3.44, -2.12, 0.002, 0.61};
  m.eos = {4569.0, 1.49, 2.17};
  return m;
}

// The copper of the Wilkins & Guinan (1973) Taylor bar (J. Appl. Phys. 44:1200)
// as DESIGN.md quotes it: E 117 GPa, ν 0.35, yield 400 MPa, linear hardening
// 100 MPa, no rate or thermal terms; EOS as OFHC copper but ρ 8930 and a bulk
// speed c0 = sqrt(K/ρ) with K = E/(3(1−2ν)) = 130 GPa. For Taylor-bar checks.
MaterialParams copper_wilkins_guinan() {
  MaterialParams m;
  m.name = "copper-wilkins-guinan";
  m.source = "Wilkins & Guinan 1973 (Taylor bar; linear hardening), EOS slope Steinberg 1996";
  m.rho0 = 8930.0;
  const double E = 117.0e9, nu = 0.35;
  m.shear_modulus = E / (2.0 * (1.0 + nu));
  m.specific_heat = 383.0;
  m.T_ref = 300.0;
  m.T_melt = 1.0e9;  // no thermal softening in that model
  m.taylor_quinney = 0.0;
  m.jc = {400.0e6, 100.0e6, 1.0, 0.0, 1.0, 1.0};
  m.damage = {1.0e3, 0.0, 0.0, 0.0, 0.0};  // no failure in that model
  const double K = E / (3.0 * (1.0 - 2.0 * nu));
  m.eos = {std::sqrt(K / m.rho0), 1.489, 2.02};
  return m;
}

// The steel of PySPH's 2D Taylor-bar example (PySPH 1.0b1,
// pysph/examples/solid_mech/taylor_bar.py), for the peer comparison
// (benchmarks/peer/pysph_taylor_bar/): ρ 7850, G 80 GPa, von Mises perfect
// plasticity Y0 = 600 MPa, Mie–Grüneisen c0 = 3630 m/s, Γ0 = 1.81. The example
// writes S = 1800, evidently S = 1.8 of iron; PySPH has no temperature, hence
// no thermal softening and no heating.
MaterialParams steel_pysph_taylor_bar() {
  MaterialParams m;
  m.name = "steel-pysph-taylor-bar";
  m.source = "PySPH 1.0b1 examples/solid_mech/taylor_bar.py (S = 1.8 for its 1800)";
  m.rho0 = 7850.0;
  m.shear_modulus = 8.0e10;
  m.specific_heat = 477.0;
  m.T_ref = 300.0;
  m.T_melt = 1.0e9;  // no thermal softening
  m.taylor_quinney = 0.0;
  m.jc = {600.0e6, 0.0, 1.0, 0.0, 1.0, 1.0};
  m.damage = {1.0e3, 0.0, 0.0, 0.0, 0.0};  // no failure
  m.eos = {3630.0, 1.8, 1.81};
  return m;
}

const std::vector<MaterialParams>& library() {
  static const std::vector<MaterialParams> lib = {aluminium_seed(), copper_ofhc(),
                                                  aluminium_6061_t6(), steel_4340(),
                                                  copper_wilkins_guinan(), steel_pysph_taylor_bar()};
  return lib;
}

}  // namespace

const MaterialParams& find_material(std::string_view name) {
  for (const auto& m : library())
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : library()) known += (known.empty() ? "" : ", ") + m.name;
  throw std::out_of_range("unknown material '" + std::string(name) + "' (known: " + known + ")");
}

bool has_material(std::string_view name) {
  for (const auto& m : library())
    if (m.name == name) return true;
  return false;
}

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (const auto& m : library()) names.push_back(m.name);
  return names;
}

}  // namespace cs::mat
