#include "solver_dispatch.hpp"

#include "cs/impact/impact_checkpoint.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/impact/run_size.hpp"
#include "output_lock.hpp"

#include <fcntl.h>   // AT_FDCWD
#include <stdio.h>   // renameat2, RENAME_EXCHANGE (glibc ≥ 2.28)

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <system_error>

#if CS_HAVE_SPH
#include "cs/sph/run.hpp"
#endif
#if CS_HAVE_FEM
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

void check_runnable(const std::string& method, const deck::Case& c, const io::RunRequest& req) {
  double bytes_per_point = 0.0;
#if CS_HAVE_SPH
  if (method == "sph") {
    sph::check_deck(c);
    bytes_per_point = impact::kSphBytesPerPoint;
  }
#endif
#if CS_HAVE_FEM
  if (method == "fem") {
    fem::check_deck(c);
    bytes_per_point = impact::kFemBytesPerPoint;
  }
#endif
  if (bytes_per_point == 0.0)
    throw std::invalid_argument("method '" + method + "' is not built into this csbench");
  const double v = req.velocity > 0.0 ? req.velocity : c.impact.velocity;
  if (const std::string why = deck::beyond_eos_fits(c, v); !why.empty())
    throw std::invalid_argument("velocity " + why);
  if (req.force) return;
  const std::string why =
      impact::exceeds(impact::estimate_run_size(c, req, bytes_per_point), impact::machine_limits(req));
  if (why.empty()) return;
  if (req.resolution == 0 || req.resolution == c.simulation.resolution)
    throw deck::error_at(c, "simulation.resolution", why);
  throw std::invalid_argument("resolution " + std::to_string(req.resolution) + ": " + why);
}

namespace {

io::ResultRecord failed_record(const std::string& method, const deck::Case& c,
                               const io::RunRequest& req, const std::string& why) {
  io::ResultRecord r;
  r.method = method;
  r.case_name = c.name;
  r.velocity_m_s = req.velocity;
  r.resolution = req.resolution;
  r.cohesion = req.cohesion;
  r.status = "failed: " + why;
  r.provenance = io::current_provenance(c.sha256);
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
  io::ResultRecord r;
  try {
    io::RunRequest staged = req;
    staged.out_dir = staging;
    // A run with checkpoints continues from the last one its killed
    // predecessor left in the staging directory (with its frames so far);
    // anything else there is the debris of an earlier attempt.
    staged.resume_from = resumable_checkpoint(method, c, req, staging);
    if (staged.resume_from.empty()) fs::remove_all(staging);
    r = run_in(method, c, staged);
    if (!fs::exists(staging)) return r;
    if (!r.ok() && io::is_complete_run(target)) {
      const fs::path kept = target.string() + ".failed";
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
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s_v%g_r%d_coh-%s", method.c_str(), velocity, resolution,
                cohesion ? "on" : "off");
  return buf;
}

}  // namespace cs::bench
