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

io::ResultRecord run_method(const std::string& method, const deck::Case& c,
                            const io::RunRequest& req) {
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
  // The solver never got to write a record: write this one, unless a complete
  // run already lives there (a failed rerun never overwrites good results).
  if (!req.out_dir.empty()) {
    const auto summary = req.out_dir / "summary.json";
    bool keep_existing = false;
    if (std::filesystem::exists(summary)) {
      try {
        keep_existing = io::read_result(summary).ok();
      } catch (const std::exception&) {
      }
    }
    if (!keep_existing) io::write_result(r, summary);
  }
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
