// The result record every run ends with, whichever method made it (DESIGN.md,
// "The result record"). Written as summary.json in the run directory and
// printed by `csbench run --json`.
#pragma once

#include "cs/mat/material_params.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cs::io {

/// Energies at the end of the run [J per metre of depth in plane strain, J in
/// axisymmetry], and the relative error of the budget.
struct EnergyBudget {
  double kinetic = 0.0;
  double internal = 0.0;   ///< stored elastic + volumetric (EOS) energy
  double plastic = 0.0;    ///< plastic work, cumulative
  double thermal = 0.0;    ///< the Taylor–Quinney share of the plastic work
  double viscous = 0.0;    ///< artificial-viscosity dissipation, cumulative
  double contact = 0.0;    ///< energy held or dissipated by the contact law
  double cohesive = 0.0;   ///< work of separation of the cohesive bonds
  double total_error_rel = 0.0;  ///< |E(t) − E(0) − W_ext| / E(0)
};

/// Whether the run's numbers are measurements (cs/impact/run_validity.hpp
/// defines each; tables read them from here).
struct Validity {
  double initial_energy = 0.0;   ///< E0: the energy in the model at t = 0 [J/m or J]
  double rebound_energy = 0.0;   ///< COR² E0
  /// The budget error over COR²: +inf without a rebound (null in JSON).
  double energy_error_over_rebound = 0.0;
  double interpenetration_m = 0.0;  ///< deepest particle material under the substrate's surface
  double tangle_depth_m = 0.0;      ///< half a spacing, D/r/2: deeper is tangled
  long long tangled_points = 0;     ///< particle points deeper than that
  long long lost_top_points = 0;    ///< undeformed-top points under the splat that eroded

  bool tangled() const { return tangled_points > 0; }
  bool crater_lost() const { return lost_top_points > 0; }
};

struct Provenance {
  std::string git_commit;
  std::string build_type;
  std::string compiler;
  int threads = 1;
  int ranks = 1;
  std::string deck_sha256;
  std::string started_utc;
  /// The particle's and the substrate's materials as the run used them, in
  /// full and in SI, under the keys of a deck's [materials.NAME] table
  /// (cs/deck/deck_materials.hpp): with the deck's values in the record,
  /// summary.json alone reruns the case.
  std::vector<mat::MaterialParams> materials;
  std::string csbench_version;  ///< the release (project version), beside the commit
};

/// The version of this csbench (CMakeLists.txt project()), as `csbench --version` prints it.
const char* csbench_version();

struct ResultRecord {
  std::string method;  ///< "sph" or "fem"
  std::string case_name;
  double velocity_m_s = 0.0;
  int resolution = 0;
  bool cohesion = false;
  std::string status = "ok";  ///< "ok" or "failed: <reason>"
  double cor = 0.0;
  bool bonded = false;
  double rebound_velocity_m_s = 0.0;
  double flattening_ratio = 0.0;
  double foot_radius_m = 0.0;   ///< largest radius / half-width of the splat (a rod's foot)
  double final_length_m = 0.0;  ///< splat extent normal to the substrate (a rod's length)
  double crater_depth_m = 0.0;
  double penetration_depth_m = 0.0;
  double max_temperature_K = 0.0;
  double max_eqps = 0.0;
  double contact_time_s = 0.0;
  EnergyBudget energy;
  /// Absent in a record that ended before its first step, and in records
  /// written before 0.28.0.
  std::optional<Validity> validity;
  long long n_points = 0;
  long long n_steps = 0;
  double wall_s = 0.0;
  double point_steps_per_s = 0.0;
  Provenance provenance;

  bool ok() const { return status == "ok"; }
};

nlohmann::json to_json(const ResultRecord& r);
ResultRecord result_from_json(const nlohmann::json& j);

/// Writes `r` as JSON to `file` through a temporary and a rename, so that a
/// crash never leaves a half-written record.
void write_result(const ResultRecord& r, const std::filesystem::path& file);
ResultRecord read_result(const std::filesystem::path& file);

/// True when run_dir/summary.json exists, parses and says "ok".
bool is_complete_run(const std::filesystem::path& run_dir);

/// True for the directories csbench keeps beside a run directory DIR, which
/// are not runs of their own: DIR.partial (a run in progress or killed),
/// DIR.failed (a failed rerun over a complete run), DIR.stale-<hash> (a run
/// of another deck, moved aside by a sweep). benchmarks/analysis/csbench_runs.py
/// (KEPT_ASIDE) applies the same rule to the names.
bool is_kept_aside(const std::filesystem::path& dir);

/// What a record must have been run with to stand for a sweep point.
struct RunIdentity {
  std::string method;
  std::string deck_sha256;  ///< the deck's bytes and its --set overrides
  double velocity_m_s = 0.0;
  int resolution = 0;
  bool cohesion = false;

  bool operator==(const RunIdentity& o) const {
    return method == o.method && deck_sha256 == o.deck_sha256 && velocity_m_s == o.velocity_m_s &&
           resolution == o.resolution && cohesion == o.cohesion;
  }
};

/// True when `r` was run with exactly `id`: same deck hash, method, speed,
/// resolution and cohesion (a complete record of another deck is stale).
bool is_run_of(const ResultRecord& r, const RunIdentity& id);

/// Writes the record of a run into its directory as summary.json, except that
/// a failed record never replaces a complete ("ok") one: it then goes to
/// summary_failed.json beside it. Returns the file written.
std::filesystem::path write_run_summary(const ResultRecord& r, const std::filesystem::path& run_dir);

/// Provenance of this build and process (git commit baked in at configure time).
Provenance current_provenance(const std::string& deck_sha256);

}  // namespace cs::io
