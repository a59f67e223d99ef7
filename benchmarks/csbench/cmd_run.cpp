// `csbench run CASE [--method sph|fem] ...`: one impact into a run directory.
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "cs/deck/deck_reader.hpp"
#include "cs/impact/impact_checkpoint.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "output_dir.hpp"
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
  std::string checkpoint_every;
  std::string restart;
  std::vector<std::string> overrides;
  bool method_given = false;  ///< --method on the command line (its default is sph)
};

constexpr int kMaxThreads = 4096;

/// runs/<case>/<method>_v<V>_r<N>_coh-<on|off>: one directory per combination.
std::filesystem::path default_run_dir(const deck::Case& c, const std::string& method,
                                      const io::RunRequest& req) {
  return std::filesystem::path("runs") / c.name /
         run_name(method, impact::run_velocity(c, req), impact::run_resolution(c, req), req.cohesion);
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

/// What `run` runs: a method, a deck and the request.
struct PlannedRun {
  std::string method;
  deck::Case c;
  io::RunRequest req;
};

/// `--restart DIR`: the run a checkpoint in DIR.partial (DIR may be the
/// .partial directory itself) belongs to, rebuilt from its header: the deck
/// with its overrides, the method and the request. The deck must still hash
/// as it did.
PlannedRun restart_of(const RunArgs& a) {
  namespace fs = std::filesystem;
  fs::path target = normal_output_path(a.restart);
  if (target.extension() == ".partial") target.replace_extension();
  const fs::path file = fs::path(target.string() + ".partial") / impact::kCheckpointFile;
  if (!fs::exists(file))
    throw std::invalid_argument("--restart " + a.restart + ": no " + file.string() +
                                " (the run finished, or was not run with --checkpoint-every)");
  if (!a.file.empty() || !a.overrides.empty() || !a.velocity.empty() || a.resolution > 0 ||
      !a.cohesion.empty() || !a.out.empty())
    throw std::invalid_argument("--restart " + a.restart + ": the checkpoint fixes the deck, "
                                "--set, --velocity, --resolution, --cohesion and --out; give "
                                "none of them");
  const impact::CheckpointHeader h = impact::read_checkpoint_header(file);
  if (a.method_given && a.method != h.run.method)
    throw std::invalid_argument("--restart " + a.restart + ": the checkpoint is of a " +
                                h.run.method + " run, not " + a.method);
  // The header passed its checksums; its values still must make a run.
  const auto bad = [&](const char* key, const std::string& why) {
    throw std::invalid_argument("--restart " + a.restart + ": " + file.string() + ": " + key + " " + why);
  };
  if (h.run.method != "sph" && h.run.method != "fem") bad("run.method", "is neither sph nor fem");
  if (h.threads < 1 || h.threads > kMaxThreads) bad("run.threads", "is outside [1, 4096]");
  if (h.run.resolution < 4 || h.run.resolution > 100000) bad("run.resolution", "is outside [4, 100000]");
  if (!(h.run.velocity_m_s > 0.0) || !std::isfinite(h.run.velocity_m_s)) bad("run.velocity", "is not > 0");
  if (!(h.every > 0.0) || !std::isfinite(h.every)) bad("run.checkpoint_every", "is not > 0");
  PlannedRun r{h.run.method, deck::load_case(h.deck_file, h.overrides), {}};
  if (r.c.sha256 != h.run.deck_sha256)
    throw std::invalid_argument("--restart " + a.restart + ": the deck " + h.deck_file.string() +
                                " (with its --set) has changed since the checkpoint was written");
  r.req.velocity = h.run.velocity_m_s;
  r.req.resolution = h.run.resolution;
  r.req.cohesion = h.run.cohesion;
  r.req.out_dir = target;
  r.req.threads = a.threads > 0 ? a.threads : h.threads;
  r.req.force = h.force || a.force;
  r.req.checkpoint_every = a.checkpoint_every.empty() ? h.every
                                                      : parse_checkpoint_interval(a.checkpoint_every);
  return r;
}

PlannedRun planned_run(const RunArgs& a) {
  if (a.file.empty()) throw std::invalid_argument("run: a CASE deck, or --restart DIR, is required");
  PlannedRun r{a.method, deck::load_case(a.file, a.overrides), {}};
  const deck::Case& c = r.c;
  io::RunRequest& req = r.req;
  req.velocity = a.velocity.empty() ? 0.0 : parse_cli_velocity(a.velocity);  // 0: the deck's
  req.resolution = a.resolution;
  req.cohesion = a.cohesion.empty() ? c.cohesion.enabled : a.cohesion == "on";
  req.out_dir = a.out.empty() ? default_run_dir(c, a.method, req) : normal_output_path(a.out);
  req.threads = a.threads;
  req.force = a.force;
  req.checkpoint_every = parse_checkpoint_interval(a.checkpoint_every);
  return r;
}

}  // namespace

double parse_checkpoint_interval(const std::string& text) {
  if (text.empty()) return 0.0;
  double t = 0.0;
  try {
    t = deck::parse_quantity(text, deck::Dimension::time);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--checkpoint-every: ") + e.what());
  }
  if (!(t > 0.0) || !std::isfinite(t))
    throw std::invalid_argument("--checkpoint-every: must be a time > 0, e.g. \"20 ns\"");
  return t;
}

void add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one impact of a case deck");
  cmd->add_option("CASE", a->file, "case deck (TOML); not with --restart")->check(CLI::ExistingFile);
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
      ->check(CLI::Range(0, kMaxThreads));
  add_limit_and_checkpoint_options(cmd, a->force, a->checkpoint_every);
  cmd->add_option("--restart", a->restart,
                  "continue the killed run of DIR from its last checkpoint (deck and options "
                  "come from the checkpoint)");
  add_set_option(cmd, a->overrides);
  cmd->callback([a, cmd] {
    a->method_given = cmd->count("--method") > 0;
    PlannedRun plan = a->restart.empty() ? planned_run(*a) : restart_of(*a);
    const deck::Case& c = plan.c;
    io::RunRequest& req = plan.req;
    req.progress = !a->json;  // the solver picks a live line (terminal) or log lines itself
    // A refusal is one line, before any directory is touched.
    check_runnable(plan.method, c, req);
    claim_run_dirs(req.out_dir);
    const io::ResultRecord r = run_method(plan.method, c, req);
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
