// `csbench materials`: the material library with the sources of its numbers.
#include "commands.hpp"

#include "cs/mat/material_library.hpp"

#include <cstdio>

namespace cs::bench {

void add_materials_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("materials", "List the material library");
  cmd->callback([] {
    for (const auto& name : mat::material_names()) {
      const mat::MaterialParams& m = mat::find_material(name);
      std::printf("%-22s rho %6.0f kg/m^3  G %5.1f GPa  A %6.1f MPa  B %6.1f MPa  n %.3f  "
                  "C %.4f  m %.3f  Tm %5.0f K  c0 %5.0f m/s  S %.3f  Gamma %.2f\n"
                  "%-22s source: %s\n",
                  m.name.c_str(), m.rho0, m.shear_modulus * 1e-9, m.jc.A * 1e-6, m.jc.B * 1e-6,
                  m.jc.n, m.jc.C, m.jc.m, m.T_melt, m.eos.c0, m.eos.S, m.eos.gamma0, "",
                  m.source.c_str());
    }
  });
}

}  // namespace cs::bench
