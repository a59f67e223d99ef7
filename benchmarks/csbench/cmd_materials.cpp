// `csbench materials [--deck DECK]`: the material library with the sources of
// its numbers, or the materials a deck defines ([materials.NAME]).
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/mat/material_library.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace cs::bench {

void print_material(const char* role, const mat::MaterialParams& m, double T0) {
  std::printf("  %-9s %s at %.0f K (Tm %.0f K)\n", role, m.name.c_str(), T0, m.T_melt);
  std::printf("            rho0 %.0f kg/m^3, G %.1f GPa, K %.1f GPa, E %.1f GPa, nu %.3f, "
              "c_L %.0f m/s\n",
              m.rho0, m.shear_modulus * 1e-9, m.bulk_modulus() * 1e-9, m.youngs_modulus() * 1e-9,
              m.poisson_ratio(), m.longitudinal_wave_speed());
  std::printf("            JC A %.1f MPa, B %.1f MPa, n %.3f, C %.4f, m %.3f; damage d1..d5 "
              "%.3g %.3g %.3g %.3g %.3g\n",
              m.jc.A * 1e-6, m.jc.B * 1e-6, m.jc.n, m.jc.C, m.jc.m, m.damage.d1, m.damage.d2,
              m.damage.d3, m.damage.d4, m.damage.d5);
  std::printf("            source: %s\n", m.source.c_str());
}

void add_materials_command(CLI::App& app) {
  auto deck_file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "materials", "List the material library, or with --deck the materials a deck defines");
  cmd->add_option("--deck", *deck_file, "a case deck: print its [materials.NAME] in full")
      ->check(CLI::ExistingFile);
  cmd->callback([deck_file] {
    if (!deck_file->empty()) {
      const deck::Case c = deck::load_case(*deck_file);
      if (c.materials.empty()) std::printf("%s defines no materials\n", deck_file->c_str());
      for (const auto& m : c.materials) {
        print_material("deck", m, m.T_ref);
        std::printf("            specific heat %.1f J/(kg K), conductivity %.4g W/(m K), T0 %.1f K, "
                    "Taylor-Quinney %.2f, eps_dot0 %.3g 1/s, EOS c0 %.1f m/s, S %.3f, Gamma %.3f\n",
                    m.specific_heat, m.thermal_conductivity, m.T_ref, m.taylor_quinney,
                    m.jc.eps_dot0, m.eos.c0, m.eos.S, m.eos.gamma0);
      }
      return;
    }
    for (const auto& name : mat::material_names()) {
      const mat::MaterialParams& m = mat::find_material(name);
      std::printf("%-22s rho %6.0f kg/m^3  G %5.1f GPa  A %6.1f MPa  B %6.1f MPa  n %.3f  "
                  "C %.4f  m %.3f  Tm %5.0f K  c0 %5.0f m/s  S %.3f  Gamma %.2f  "
                  "cp %4.0f J/(kg K)  k %5.1f W/(m K)\n"
                  "%-22s source: %s\n",
                  m.name.c_str(), m.rho0, m.shear_modulus * 1e-9, m.jc.A * 1e-6, m.jc.B * 1e-6,
                  m.jc.n, m.jc.C, m.jc.m, m.T_melt, m.eos.c0, m.eos.S, m.eos.gamma0,
                  m.specific_heat, m.thermal_conductivity, "", m.source.c_str());
    }
  });
}

}  // namespace cs::bench
