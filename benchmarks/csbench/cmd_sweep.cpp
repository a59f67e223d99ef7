// `csbench sweep CASE [--methods sph,fem] [--velocities 500:1000:50]
//  [--cohesion on,off] [--resolutions 20,40] [--refine] [--out DIR]`.
// MPI-aware: `mpirun -n K csbench sweep ...` runs K impacts at once.
#include "commands.hpp"

#include "cs/deck/case_deck.hpp"
#include "mpi_context.hpp"
#include "output_dir.hpp"
#include "output_lock.hpp"
#include "solver_dispatch.hpp"
#include "sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace cs::bench {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ',');)
    if (!p.empty()) out.push_back(p);
  return out;
}

struct SweepArgs {
  std::string file;
  std::string methods = "sph";
  std::string velocities;
  std::string cohesion = "off";
  std::string resolutions;
  bool refine = false;
  double bracket = 10.0;
  std::string out;
  int threads = 0;
  bool force = false;
  std::string checkpoint_every;
  std::vector<std::string> overrides;
};

}  // namespace

void add_sweep_command(CLI::App& app, const MpiContext& mpi) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Velocity sweep of a case: every combination, "
                                              "optional bisection of the deposition window");
  cmd->add_option("CASE", a->file, "case deck (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--methods", a->methods, "comma list of sph, fem")->capture_default_str();
  cmd->add_option("--velocities", a->velocities,
                  "start:stop:step or a comma list [m/s] (default: the deck's [impact] velocities)");
  cmd->add_option("--cohesion", a->cohesion, "on, off or on,off")->capture_default_str();
  cmd->add_option("--resolutions", a->resolutions, "comma list (default: the deck's resolution)");
  cmd->add_flag("--refine", a->refine,
                "bisect each rebound/deposit transition until its bracket is at most --bracket wide");
  cmd->add_option("--bracket", a->bracket, "target bracket width for --refine [m/s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out,-o", a->out, "sweep directory (default runs/<case>/sweep)");
  cmd->add_option("--threads,-t", a->threads, "OpenMP threads per run (default: cores / ranks)")
      ->check(CLI::Range(0, 4096));
  add_limit_and_checkpoint_options(cmd, a->force, a->checkpoint_every);
  add_set_option(cmd, a->overrides);
  cmd->callback([a, &mpi] {
    const deck::Case c = deck::load_case(a->file, a->overrides);
    SweepOptions opt;
    opt.methods = split(a->methods);
    if (opt.methods.empty()) throw std::invalid_argument("--methods '" + a->methods + "' lists no method");
    const auto built = available_methods();
    for (const auto& m : opt.methods)
      if (std::find(built.begin(), built.end(), m) == built.end())
        throw std::invalid_argument("--methods: '" + m + "' is not built into this csbench");
    if (!a->velocities.empty()) opt.velocities = parse_velocity_list(a->velocities);
    opt.cohesion.clear();
    for (const auto& s : split(a->cohesion)) {
      if (s != "on" && s != "off") throw std::invalid_argument("--cohesion: expected on, off or on,off");
      opt.cohesion.push_back(s == "on");
    }
    if (opt.cohesion.empty()) throw std::invalid_argument("--cohesion '" + a->cohesion + "' lists neither on nor off");
    if (!a->resolutions.empty()) opt.resolutions = parse_resolution_list(a->resolutions);
    opt.refine = a->refine;
    opt.bracket_width = a->bracket;
    opt.out_dir = a->out.empty() ? std::filesystem::path("runs") / c.name / "sweep"
                                 : normal_output_path(a->out);
    opt.threads = a->threads;
    opt.force = a->force;
    opt.checkpoint_every = parse_checkpoint_interval(a->checkpoint_every);
    check_grid(c, opt);
    claim_output_dir(opt.out_dir, OutputKind::sweep);  // before anything is written there
    // One sweep per directory: rank 0 holds the lock for all ranks, to the
    // last table written; a second sweep into it stops here, having run nothing.
    std::unique_ptr<OutputLock> lock;
    std::string lock_error;
    if (mpi.rank() == 0) {
      try {
        lock = std::make_unique<OutputLock>(opt.out_dir);
      } catch (const std::exception& e) {
        lock_error = e.what();
      }
    }
    if (mpi.sum(lock_error.empty() ? 0 : 1) > 0)
      throw std::runtime_error(mpi.rank() == 0 ? lock_error : "rank 0 could not lock the sweep");
    const SweepOutcome out = run_sweep(c, opt, mpi);
    if (mpi.rank() != 0) return;
    write_sweep_tables(c, opt, out);
    int failed = 0;
    for (const auto& r : out.records) failed += r.ok() ? 0 : 1;
    std::printf("sweep %s: %zu runs (%d run now, %d already complete, %d failed) -> %s\n",
                c.name.c_str(), out.records.size(), out.runs_executed, out.runs_skipped, failed,
                (opt.out_dir / "sweep.csv").string().c_str());
    for (const auto& t : out.transitions)
      std::printf("  %s r=%d cohesion %s: %s velocity %.1f m/s, bracket [%g, %g]%s%s\n",
                  t.series.method.c_str(), t.series.resolution, t.series.cohesion ? "on" : "off",
                  t.kind.c_str(), t.estimate(), t.lo, t.hi, t.note.empty() ? "" : " — ",
                  t.note.c_str());
  });
}

}  // namespace cs::bench
