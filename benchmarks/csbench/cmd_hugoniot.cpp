// `csbench hugoniot --material NAME --velocity V`: the shock state of a
// symmetric planar impact, from the material's Mie–Grüneisen EOS.
#include "commands.hpp"

#include "cs/deck/deck_reader.hpp"
#include "cs/mat/hugoniot.hpp"
#include "cs/mat/material_library.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace cs::bench {

void add_hugoniot_command(CLI::App& app) {
  struct Args {
    std::string material = "aluminium-seed";
    std::string velocity;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("hugoniot", "Shock state of a symmetric planar impact (EOS)");
  cmd->add_option("--material,-m", args->material, "material name (see `csbench materials`)")
      ->capture_default_str();
  cmd->add_option("--velocity,-v", args->velocity, "impact (closing) speed, e.g. 780 or \"780 m/s\"")
      ->required();
  cmd->callback([args] {
    const mat::MaterialParams& m = mat::find_material(args->material);
    const double v = deck::parse_quantity(args->velocity, deck::Dimension::velocity);
    const mat::ShockState s = mat::symmetric_impact_shock(m, v);
    const mat::ShockState lin = mat::linear_us_up_shock(m, v);
    std::printf("symmetric planar impact of %s on %s at %.1f m/s (Mie-Gruneisen EOS, seed Eqs. 7-9)\n",
                m.name.c_str(), m.name.c_str(), v);
    std::printf("  particle velocity up   %10.1f m/s\n", s.particle_velocity);
    std::printf("  shock velocity    Us   %10.1f m/s\n", s.shock_velocity);
    std::printf("  pressure          P    %10.3f GPa\n", s.pressure * 1e-9);
    std::printf("  compression  rho/rho0-1 %9.5f\n", s.compression);
    std::printf("  density           rho  %10.1f kg/m^3\n", s.density);
    std::printf("  (linear Us-up reference: Us = %.1f m/s, P = %.3f GPa, diff %.2f %%)\n",
                lin.shock_velocity, lin.pressure * 1e-9,
                100.0 * (s.pressure - lin.pressure) / lin.pressure);
  });
}

}  // namespace cs::bench
