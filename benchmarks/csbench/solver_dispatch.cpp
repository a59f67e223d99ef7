#include "solver_dispatch.hpp"

#include "cs/impact/impact_checkpoint.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/impact/run_size.hpp"
#include "output_dir.hpp"
#include "output_lock.hpp"

#include <fcntl.h>   // AT_FDCWD
#include <stdio.h>   // renameat2, RENAME_EXCHANGE (glibc ≥ 2.28)

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <system_error>

#if CS_HAVE_SPH
#include "cs/sph/run.hpp"
#include "cs/sph/sph_options.hpp"
#endif
#if CS_HAVE_FEM
#include "cs/fem/fem_options.hpp"
#include "cs/fem/run.hpp"
#endif

namespace cs::bench {

namespace fs = std::filesystem;

std::vector<std::string> available_methods() {
  std::vector<std::string> m;
#if CS_HAVE_SPH
  m.push_back("sph");
#endif
#if CS_HAVE_FEM
  m.push_back("fem");
#endif
  return m;
}

std::vector<std::string> research_options(const std::string& method, const deck::Case& c) {
#if CS_HAVE_SPH
  if (method == "sph") return sph::research_options(c);
#endif
#if CS_HAVE_FEM
  if (method == "fem") return fem::research_options(c);
#endif
  (void)method, (void)c;
  return {};
}

void check_runnable(const std::string& method, const deck::Case& c, const io::RunRequest& req) {
  impact::StepModel model;
#if CS_HAVE_SPH
  if (method == "sph") model = sph::check_deck(c);
#endif
#if CS_HAVE_FEM
  if (method == "fem") model = fem::check_deck(c);
#endif
  if (model.bytes_per_point == 0.0)
    throw std::invalid_argument("method '" + method + "' is not built into this csbench");
  const double v = impact::run_velocity(c, req);
  if (const std::string why = deck::beyond_eos_fits(c, v); !why.empty())
    throw std::invalid_argument("velocity " + why);
  // A deck value refused at the deck's own resolution names its key; at a
  // resolution the command line asked for, the resolution.
  const bool deck_resolution = impact::run_resolution(c, req) == c.simulation.resolution;
  auto refuse = [&](const impact::Refusal& why) {
    if (deck_resolution || why.key != "simulation.resolution") throw deck::error_at(c, why.key, why.why);
    throw std::invalid_argument("resolution " + std::to_string(impact::run_resolution(c, req)) + ": " +
                                why.why);
  };
  if (const impact::Refusal why = impact::unresolvable_body(c, req); !why.empty()) refuse(why);
  if (const double arrival = c.impact.gap / v; c.simulation.end_time <= arrival) {
    char why[200];
    std::snprintf(why, sizeof why, "%.4g s ends before the particle reaches the substrate "
                  "(impact.gap / velocity = %.4g s)", c.simulation.end_time, arrival);
    refuse({"simulation.end_time", why});
  }
  if (req.force) return;
  const impact::Refusal why =
      impact::exceeds(impact::estimate_run_size(c, req, model), impact::machine_limits(req));
  if (!why.empty()) refuse(why);
}

namespace {

/// The record of a run refused before its solver started: the same identity
/// and provenance as a record the solver writes (impact::start_record).
io::ResultRecord failed_record(const std::string& method, const deck::Case& c,
                               const io::RunRequest& req, const std::string& why) {
  io::ResultRecord r = impact::start_record(method, c, req);
  r.status = "failed: " + why;
  return r;
}

io::ResultRecord run_in(const std::string& method, const deck::Case& c, const io::RunRequest& req) {
  try {
    check_runnable(method, c, req);
#if CS_HAVE_SPH
    if (method == "sph") return sph::run(c, req);
#endif
#if CS_HAVE_FEM
    if (method == "fem") return fem::run(c, req);
#endif
  } catch (const std::exception& e) {
    // Refused before the start, or the solver could not write its record.
    io::ResultRecord r = failed_record(method, c, req, e.what());
    if (!req.out_dir.empty()) impact::write_summary_making_room(r, req.out_dir);
    return r;
  }
  return failed_record(method, c, req, "unreachable");
}

/// The checkpoint in `staging` when it belongs to this very run and the run
/// asks for checkpoints; empty otherwise (the staging directory is then
/// cleared). One of another run is reported and not used.
fs::path resumable_checkpoint(const std::string& method, const deck::Case& c,
                              const io::RunRequest& req, const fs::path& staging) {
  const fs::path file = staging / impact::kCheckpointFile;
  if (!(req.checkpoint_every > 0.0) || !fs::exists(file)) return {};
  try {
    const impact::CheckpointHeader h = impact::read_checkpoint_header(file);
    if (h.run == impact::run_identity(method, c, req)) {
      const std::string commit = io::current_provenance(c.sha256).git_commit;
      if (h.commit != commit)
        std::fprintf(stderr, "warning: %s was written by csbench %s, this is %s: the result may "
                     "differ from an uninterrupted run in the last bits\n", file.c_str(),
                     h.commit.c_str(), commit.c_str());
      return file;
    }
    std::fprintf(stderr, "%s: a checkpoint of another run (deck, speed, resolution or cohesion "
                 "changed); starting over\n", file.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: not usable (%s); starting over\n", file.c_str(), e.what());
  }
  return {};
}

/// Puts the finished `staging` directory at `target` in one step: a kill at
/// any moment leaves either the old complete target or the new one there,
/// never neither (the old one ends up in `staging`, removed on the next run).
void replace_atomically(const fs::path& staging, const fs::path& target) {
  if (!fs::exists(target)) {
    fs::rename(staging, target);
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0)
    throw std::runtime_error("cannot move " + staging.string() + " into place: " +
                             std::strerror(errno));
  fs::remove_all(staging);
}

}  // namespace

io::ResultRecord run_method(const std::string& method, const deck::Case& c,
                            const io::RunRequest& req) {
  if (req.out_dir.empty()) return run_in(method, c, req);
  // One writer per run directory; a second one gets a failed record, written
  // nowhere (the directory is the first one's).
  std::unique_ptr<OutputLock> lock;
  try {
    lock = std::make_unique<OutputLock>(req.out_dir);
  } catch (const std::exception& e) {
    return failed_record(method, c, req, e.what());
  }
  // Run into DIR.partial and move it into place only at the end, so that a
  // failed run never overwrites a complete one (summary, series or frames):
  // its files then go to DIR.failed instead.
  const fs::path target = req.out_dir;
  const fs::path staging = target.string() + ".partial";
  const fs::path kept = target.string() + ".failed";
  io::ResultRecord r;
  try {
    // Every directory this run may replace or delete must be csbench's: a
    // refusal touches nothing and is recorded nowhere.
    claim_run_dirs(target);
  } catch (const std::exception& e) {
    return failed_record(method, c, req, e.what());
  }
  try {
    io::RunRequest staged = req;
    staged.out_dir = staging;
    // A run with checkpoints continues from the last one its killed
    // predecessor left in the staging directory (with its frames so far);
    // anything else there is the debris of an earlier attempt.
    staged.resume_from = resumable_checkpoint(method, c, req, staging);
    if (staged.resume_from.empty()) fs::remove_all(staging);
    mark_output_dir(staging, OutputKind::run);
    r = run_in(method, c, staged);
    if (!r.ok() && fs::exists(staging / impact::kCheckpointFile)) {
      // A failed run that can still be continued keeps its checkpoint where
      // --restart and the next sweep look for it; the target gets the
      // failed record (unless it holds a complete run), so that a sweep
      // counts the point as failed.
      if (!io::is_complete_run(target)) {
        mark_output_dir(target, OutputKind::run);
        impact::write_summary_making_room(r, target);
      }
      return r;
    }
    if (!r.ok() && io::is_complete_run(target)) {
      fs::remove_all(kept);
      fs::rename(staging, kept);
    } else {
      replace_atomically(staging, target);
    }
  } catch (const std::exception& e) {
    // The disk refused the move itself: the record says so, the target is untouched.
    r = failed_record(method, c, req, e.what());
  }
  return r;
}

std::string run_name(const std::string& method, double velocity, int resolution, bool cohesion) {
  // The shortest decimal that reads back as this very double: two velocities
  // never share a name (%g gave 600 for 600.0001), and 600 stays "600".
  char v[64];
  const auto end = std::to_chars(v, v + sizeof v, velocity).ptr;
  return method + "_v" + std::string(v, end) + "_r" + std::to_string(resolution) + "_coh-" +
         (cohesion ? "on" : "off");
}

}  // namespace cs::bench
