// `csbench run CASE [--method sph|fem] ...`: one impact into a run directory.
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/deck/deck_reader.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>


#include "solver_dispatch.hpp"

namespace cs::bench {
namespace {

struct RunArgs {
  std::string file;
  std::string method = "sph";
  std::string velocity;
  int resolution = 0;
  std::string cohesion;
  std::string out;
  bool json = false;
  int threads = 0;
  bool force = false;
  std::vector<std::string> overrides;
};

/// runs/<case>/<method>_v<V>_r<N>_coh-<on|off>: one directory per combination.
std::filesystem::path default_run_dir(const deck::Case& c, const std::string& method,
                                      const io::RunRequest& req) {
  return std::filesystem::path("runs") / c.name /
         run_name(method, req.velocity, req.resolution, req.cohesion);
}

double parse_cli_velocity(const std::string& text) {
  double v = 0.0;
  try {
    v = deck::parse_quantity(text, deck::Dimension::velocity);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--velocity: ") + e.what());
  }
  if (!(v > 0.0)) throw std::invalid_argument("--velocity: must be > 0");
  return v;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one impact of a case deck");
  cmd->add_option("CASE", a->file, "case deck (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--method", a->method, "sph or fem")
      ->check(CLI::IsMember({"sph", "fem"}))
      ->capture_default_str();
  cmd->add_option("--velocity,-v", a->velocity, "impact speed (default: the deck's), e.g. 780");
  cmd->add_option("--resolution,-r", a->resolution, "points across the particle diameter")
      ->check(CLI::Range(4, 100000));
  cmd->add_option("--cohesion", a->cohesion, "on or off (default: the deck's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--out,-o", a->out, "run directory (default runs/<case>/<method>_v…_r…_coh-…)");
  cmd->add_flag("--json", a->json, "print the result record as JSON on stdout");
  cmd->add_option("--threads,-t", a->threads, "OpenMP threads (default: OMP_NUM_THREADS or all)")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("--force", a->force, "run beyond the memory, work and disk limits");
  add_set_option(cmd, a->overrides);
  cmd->callback([a] {
    const deck::Case c = deck::load_case(a->file, a->overrides);
    io::RunRequest req;
    req.velocity = a->velocity.empty()
                       ? c.impact.velocity
                       : parse_cli_velocity(a->velocity);
    req.resolution = a->resolution > 0 ? a->resolution : c.simulation.resolution;
    req.cohesion = a->cohesion.empty() ? c.cohesion.enabled : a->cohesion == "on";
    req.out_dir = a->out.empty() ? default_run_dir(c, a->method, req) : std::filesystem::path(a->out);
    req.progress = !a->json;  // the solver picks a live line (terminal) or log lines itself
    req.threads = a->threads;
    req.force = a->force;
    check_runnable(a->method, c, req);  // a refusal is one line, before any directory is touched
    const io::ResultRecord r = run_method(a->method, c, req);
    if (a->json) std::cout << io::to_json(r).dump(2) << '\n';
    else
      std::printf("%s %s v=%.0f m/s r=%d cohesion=%s: %s, COR %.3f, bonded %s, %lld steps, "
                  "%.1f s, %.3g point-steps/s -> %s\n",
                  r.method.c_str(), r.case_name.c_str(), r.velocity_m_s, r.resolution,
                  r.cohesion ? "on" : "off", r.status.c_str(), r.cor, r.bonded ? "yes" : "no",
                  r.n_steps, r.wall_s, r.point_steps_per_s, req.out_dir.string().c_str());
    if (!r.ok()) throw std::runtime_error(r.status);
  });
}

}  // namespace cs::bench
