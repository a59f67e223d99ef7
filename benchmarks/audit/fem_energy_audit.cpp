// What the FEM reference's energy error is made of: one impact of the seed
// deck, its budget error split into
//   R  the re-weighting of the Gauss points' masses (energies.cpp), booked by
//      ExplicitSolver::reweighted_internal_energy();
//   N  the contact's non-conservation: the contact forces' own work (trapezoid
//      rule, ExplicitSolver::contact_work()) plus what the springs and bonds
//      hold, which is zero for forces that are the gradient of that energy;
//      split into the steps right after an erosion (the surfaces rebuilt:
//      springs that appear or vanish loaded) and all the others;
//   Q  the rest, err − R − N: the scheme's own error.
// All as % of E0, at the end time. With --pairs, N split by what each
// penalty pair did (the contact audit, contact_audit.hpp), per time
// bin, and the nodes that made most of it. Used for results/fem_energy_audit.md
// (scripts/make_results.sh energy_audit).
//
//   fem_energy_audit --velocity 700 --resolution 20 --geometry axisymmetric --conduction --pairs
#include "contact_audit.hpp"
#include "cs/deck/case_deck.hpp"
#include "cs/fem/explicit_solver.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

namespace {

/// The contact audit's classes (% of E0), per time bin, and its top nodes.
void print_pair_audit(const cs::fem::ContactAudit& a, double E0, double N_percent) {
  using cs::fem::PairChange;
  double sum = 0.0;
  std::printf("N by what the pair did [%% of E0]:\n");
  for (int k = 0; k < cs::fem::n_pair_changes; ++k) {
    sum += a.non_conservation[static_cast<std::size_t>(k)];
    std::printf("  %-20s %+9.4f  (%lld pair-steps)\n", to_string(static_cast<PairChange>(k)).c_str(),
                100.0 * a.non_conservation[static_cast<std::size_t>(k)] / E0,
                a.pair_steps[static_cast<std::size_t>(k)]);
  }
  std::printf("  %-20s %+9.4f  (area term, bonds, nodes off the surfaces)\n", "rest", N_percent - 100.0 * sum / E0);
  std::printf("per %g ns [%% of E0], columns as above:\n", a.bin_width * 1e9);
  for (std::size_t b = 0; b < a.by_time.size(); ++b) {
    std::printf("  %5.0f", static_cast<double>(b) * a.bin_width * 1e9);
    for (double v : a.by_time[b]) std::printf(" %+8.4f", 100.0 * v / E0);
    std::printf("\n");
  }
  std::printf("nodes [%% of E0]: node body total | largest gain at t [ns] (x, y) [um] by, gap/h\n");
  for (const auto& n : a.nodes)
    std::printf("  %6u %d %+8.4f | %+8.4f at %6.2f (%7.3f, %7.3f) %s, %.3f\n", n.node, n.slave_body,
                100.0 * n.total / E0, 100.0 * n.largest_gain / E0, n.time_of_largest * 1e9,
                n.position_of_largest[0] * 1e6, n.position_of_largest[1] * 1e6,
                to_string(n.change_of_largest).c_str(),
                n.penalty_length_of_largest > 0.0 ? n.gap_of_largest / n.penalty_length_of_largest : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cs;
  CLI::App app{"Splits the FEM reference's energy error of one seed impact into its terms",
               "fem_energy_audit"};
  double velocity = 700.0, end_ns = 80.0, cfl = 0.6, penalty = 0.5;
  int resolution = 12;
  std::string geometry = "axisymmetric";
  bool conduction = false, conservative = false, no_vertex = false, no_erosion = false, pairs = false;
  double bin_ns = 10.0;
  app.add_option("--velocity", velocity, "impact velocity [m/s]");
  app.add_option("--resolution", resolution, "points across the particle's diameter");
  app.add_option("--geometry", geometry, "axisymmetric or plane_strain")
      ->check(CLI::IsMember({"axisymmetric", "plane_strain"}));
  app.add_option("--end-time", end_ns, "end time [ns]");
  app.add_option("--cfl", cfl, "[fem] cfl");
  app.add_option("--contact-penalty", penalty, "[fem] contact_penalty");
  app.add_flag("--conduction", conduction, "[simulation] heat_conduction = true");
  app.add_flag("--conservative-penalty", conservative, "[fem.experimental] conservative_penalty = true");
  app.add_flag("--no-vertex-contact", no_vertex, "[fem.experimental] vertex_contact = false");
  app.add_flag("--no-erosion", no_erosion, "[fem] erosion = false");
  app.add_flag("--pairs", pairs,
               "also split N by what each penalty pair did (benchmarks/audit/contact_audit.hpp), per time bin, "
               "and list the nodes that made most of it");
  app.add_option("--bin", bin_ns, "the time bins of --pairs [ns]");
  CLI11_PARSE(app, argc, argv);

  deck::Case c = deck::load_case(CS_SOURCE_DIR "/benchmarks/cases/al_on_al_seed.toml");
  c.geometry = geometry == "axisymmetric" ? deck::Geometry::axisymmetric : deck::Geometry::plane_strain;
  c.simulation.heat_conduction = conduction;
  io::RunRequest req;
  req.velocity = velocity;
  req.resolution = resolution;
  req.cohesion = false;
  fem::Problem p = fem::make_problem(c, req);
  p.threads = 1;
  p.options.cfl = cfl;
  p.options.contact_penalty = penalty;
  p.options.conservative_penalty = conservative;
  p.options.vertex_contact = !no_vertex;
  p.options.erosion = !no_erosion;
  fem::ExplicitSolver s(p);
  cs::fem::ContactAuditor audit(bin_ns * 1e-9);
  if (pairs) s.set_contact_observer(&audit);

  const double E0 = s.energies().total();
  const auto budget_error = [&] { return (s.energies().total() - E0 - s.external_work()) / E0; };
  const auto contact_closure = [&] {
    const fem::Energies E = s.energies();
    return (s.contact_work() + E.contact + E.cohesive) / E0;
  };
  // The contact forces of the step after an erosion meet the rebuilt
  // surfaces; its N, and the erosion step's own, count as "at erosions".
  double N_last = 0.0, N_at_erosions = 0.0;
  std::size_t eroded_last = 0;
  int after_erosion = 0;
  bool ok = true;
  while (s.time() < end_ns * 1e-9) {
    if (!s.step()) {
      ok = false;
      break;
    }
    const double N = contact_closure();
    if (s.n_eroded() != eroded_last) after_erosion = 2;
    if (after_erosion > 0) {
      N_at_erosions += N - N_last;
      --after_erosion;
    }
    N_last = N;
    eroded_last = s.n_eroded();
  }
  const double err = budget_error(), R = s.reweighted_internal_energy() / E0, N = contact_closure();
  std::printf("%s %g m/s r=%d%s%s%s%s cfl %g f_s %g: %s at %.1f ns; error %+.4f %%, R %+.4f %%, "
              "N %+.4f %% (at erosions %+.4f %%, elsewhere %+.4f %%), Q %+.4f %%; eroded %zu elements, "
              "%.3g %% of E0; %lld steps\n",
              geometry.c_str(), velocity, resolution, conduction ? " conduction" : "",
              conservative ? " conservative" : "", no_vertex ? " no-vertex" : "",
              no_erosion ? " no-erosion" : "", cfl, penalty, ok ? "ok" : s.failure().c_str(),
              s.time() * 1e9, 100.0 * err, 100.0 * R, 100.0 * N, 100.0 * N_at_erosions,
              100.0 * (N - N_at_erosions), 100.0 * (err - R - N), s.n_eroded(),
              100.0 * s.energies().eroded / E0, s.n_steps());
  if (pairs) print_pair_audit(audit.report(15), E0, 100.0 * N);
  return ok ? 0 : 1;
}
