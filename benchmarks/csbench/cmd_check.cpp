// `csbench check CASE [--methods sph,fem]`: validates a deck strictly and
// refuses whatever `run` would refuse before starting (check_runnable: the
// methods' sections and limits, the EOS fits, the run size); prints what the
// deck describes; runs nothing.
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/mat/hugoniot.hpp"
#include "solver_dispatch.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace cs::bench {

void add_check_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  auto methods = std::make_shared<std::vector<std::string>>(available_methods());
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a case deck, refusing what `run` would refuse, and print what it describes");
  cmd->add_option("CASE", *file, "case deck (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--methods", *methods, "the methods that must run it (default: every one built)")
      ->delimiter(',')
      ->check(CLI::IsMember(available_methods()));
  add_set_option(cmd, *overrides);
  cmd->callback([file, overrides, methods] {
    const deck::Case c = deck::load_case(*file, *overrides);
    // The limits of a run into its default directory (runs/<case>/...): the
    // free disk there too, as `run` would measure it.
    io::RunRequest req;
    req.out_dir = std::filesystem::path("runs") / c.name;
    for (const auto& m : *methods) check_runnable(m, c, req);
    for (const auto& m : *methods)
      for (const std::string& key : research_options(m, c))
        std::fprintf(stderr, "csbench: warning: %s: %s is a research option: no measurement makes it a "
                     "user's choice (cs/%s/%s_options.hpp)\n", c.file.string().c_str(), key.c_str(),
                     m.c_str(), m.c_str());
    const auto& p = c.particle;
    const auto& s = c.substrate;
    const mat::MaterialParams mp = deck::particle_material(c);
    const mat::MaterialParams ms = deck::substrate_material(c);
    std::printf("%s: valid deck (sha256 %.12s…)\n", c.file.string().c_str(), c.sha256.c_str());
    std::printf("case      %s — %s\n", c.name.c_str(), c.description.c_str());
    std::printf("geometry  %s\n", deck::to_string(c.geometry));
    if (p.shape == deck::ParticleShape::disc)
      std::printf("particle  disc, D = %.2f um", p.diameter * 1e6);
    else
      std::printf("particle  rectangle %.2f x %.2f um (D = its width)", p.diameter * 1e6,
                  p.height * 1e6);
    std::printf("; substrate %.1f x %.1f um (%.1f D x %.1f D), %s\n", s.width * 1e6,
                s.depth * 1e6, s.width / p.diameter, s.depth / p.diameter,
                s.rigid ? "rigid"
                        : (std::string("base ") + (s.fix_base ? "fixed" : "free") + ", sides " +
                           (s.fix_sides ? "fixed" : "free"))
                              .c_str());
    if (!s.rigid && s.absorbing.enabled()) {
      std::printf("          absorbing layer along base and sides (both methods): %.1f um, "
                  "peak damping rate %.2f c_L / width\n",
                  s.absorbing.width * 1e6, s.absorbing.strength);
    } else if (!s.rigid) {
      std::printf("          reflecting base and sides (absorbing_width 0)\n");
    }
    print_material("particle", mp, p.temperature);
    print_material("substrate", ms, s.temperature);
    std::printf("impact    %.1f m/s across a %.3f um gap; sweep %zu velocities", c.impact.velocity,
                c.impact.gap * 1e6, c.impact.velocities.size());
    if (!c.impact.velocities.empty())
      std::printf(" %.0f..%.0f m/s", c.impact.velocities.front(), c.impact.velocities.back());
    std::printf("\n");
    const double E_kin_per_mass = 0.5 * c.impact.velocity * c.impact.velocity;
    std::printf("          specific kinetic energy %.3g J/kg = %.0f K if all heated (c_p %.0f)\n",
                E_kin_per_mass, E_kin_per_mass / mp.specific_heat, mp.specific_heat);
    if (c.particle.material == c.substrate.material) {
      const mat::ShockState sh = mat::symmetric_impact_shock(mp, c.impact.velocity);
      std::printf("          1D shock pressure at contact %.2f GPa (csbench hugoniot)\n",
                  sh.pressure * 1e-9);
    }
    if (!(c.cohesion.critical_opening > 0.0)) {
      std::printf("cohesion  none (the deck has no [cohesion])\n");
    } else {
      const mat::CohesiveLaw law = c.cohesion.cohesive_law();
      std::printf("cohesion  %s, %s: traction %.3g MPa, delta_c %.3g um, G_c %.3g J/m^2, "
                  "shear weight %.3g\n",
                  c.cohesion.enabled ? "on" : "off (when switched on)", mat::to_string(law.shape()),
                  law.traction_strength() * 1e-6, law.critical_opening() * 1e6,
                  law.fracture_energy(), law.shear_weight());
    }
    std::printf("run       end %.1f ns, resolution %d points per diameter (dx %.3f um), "
                "plasticity %s, damage %s, Taylor-Quinney %.2f\n",
                c.simulation.end_time * 1e9, c.simulation.resolution,
                p.diameter / c.simulation.resolution * 1e6, c.simulation.plasticity ? "on" : "off",
                c.simulation.damage_degradation ? "degrades stress" : "indicator",
                c.simulation.taylor_quinney);
    std::printf("output    %d frames\n", c.output.frames);
    std::printf("solvers   [sph] %s, [fem] %s; runnable by", c.sph ? "given" : "defaults",
                c.fem ? "given" : "defaults");
    for (const auto& m : *methods) std::printf(" %s", m.c_str());
    std::printf("\n");
  });
}

}  // namespace cs::bench
