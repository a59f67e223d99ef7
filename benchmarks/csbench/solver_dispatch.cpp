#include "solver_dispatch.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

#if CS_HAVE_SPH
#include "cs/sph/run.hpp"
#include "cs/sph/sph_options.hpp"
#endif
#if CS_HAVE_FEM
#include "cs/fem/fem_options.hpp"
#include "cs/fem/run.hpp"
#endif

namespace cs::bench {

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
}  // namespace

namespace {
io::ResultRecord run_in(const std::string& method, const deck::Case& c, const io::RunRequest& req) {
  io::ResultRecord r;
  try {
#if CS_HAVE_SPH
    if (method == "sph") return sph::run(c, req);
#endif
#if CS_HAVE_FEM
    if (method == "fem") return fem::run(c, req);
#endif
    r = failed_record(method, c, req, "method '" + method + "' is not built into this csbench");
  } catch (const std::exception& e) {
    r = failed_record(method, c, req, e.what());
  }
  // The solver never got to write a record: write this one.
  if (!req.out_dir.empty()) io::write_run_summary(r, req.out_dir);
  return r;
}

}  // namespace

io::ResultRecord run_method(const std::string& method, const deck::Case& c,
                            const io::RunRequest& req) {
  if (req.out_dir.empty()) return run_in(method, c, req);
  // Run into DIR.partial and move it into place only at the end, so that a
  // failed run never overwrites a complete one (summary, series or frames):
  // its files then go to DIR.failed instead.
  namespace fs = std::filesystem;
  const fs::path target = req.out_dir;
  const fs::path staging = target.string() + ".partial";
  fs::remove_all(staging);
  io::RunRequest staged = req;
  staged.out_dir = staging;
  const io::ResultRecord r = run_in(method, c, staged);
  const fs::path destination =
      !r.ok() && io::is_complete_run(target) ? fs::path(target.string() + ".failed") : target;
  fs::remove_all(destination);
  if (fs::exists(staging)) fs::rename(staging, destination);
  return r;
}

void validate_solver_sections(const deck::Case& c) {
#if CS_HAVE_SPH
  (void)sph::parse_sph_options(c);
#endif
#if CS_HAVE_FEM
  (void)fem::parse_fem_options(c);
#endif
  (void)c;
}

std::string run_name(const std::string& method, double velocity, int resolution, bool cohesion) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s_v%g_r%d_coh-%s", method.c_str(), velocity, resolution,
                cohesion ? "on" : "off");
  return buf;
}

}  // namespace cs::bench
