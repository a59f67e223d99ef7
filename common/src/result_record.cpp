// JSON form of the result record (DESIGN.md) and its atomic writing.
#include "cs/io/result_record.hpp"
#include "cs/io/sha256.hpp"
#include "cs/io/text_output.hpp"

#include "cs_git_version.hpp"  // generated at build time: CS_GIT_COMMIT

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <stdexcept>

#ifndef CS_VERSION
#define CS_VERSION "unknown"
#endif
#ifndef CS_BUILD_TYPE
#define CS_BUILD_TYPE "unknown"
#endif
#ifndef CS_COMPILER
#define CS_COMPILER "unknown"
#endif

namespace cs::io {

using nlohmann::json;

namespace {

// A material under the keys of a deck's [materials.NAME] table, in SI.
json material_json(const mat::MaterialParams& m) {
  return json{{"name", m.name},
              {"source", m.source},
              {"density", m.rho0},
              {"shear_modulus", m.shear_modulus},
              {"eos_c0", m.eos.c0},
              {"eos_S", m.eos.S},
              {"eos_gamma0", m.eos.gamma0},
              {"specific_heat", m.specific_heat},
              {"reference_temperature", m.T_ref},
              {"melting_temperature", m.T_melt},
              {"taylor_quinney", m.taylor_quinney},
              {"thermal_conductivity", m.thermal_conductivity},
              {"jc_A", m.jc.A},
              {"jc_B", m.jc.B},
              {"jc_n", m.jc.n},
              {"jc_C", m.jc.C},
              {"jc_m", m.jc.m},
              {"jc_reference_strain_rate", m.jc.eps_dot0},
              {"damage_d1", m.damage.d1},
              {"damage_d2", m.damage.d2},
              {"damage_d3", m.damage.d3},
              {"damage_d4", m.damage.d4},
              {"damage_d5", m.damage.d5}};
}

mat::MaterialParams material_from_json(const json& j) {
  mat::MaterialParams m;
  m.name = j.at("name").get<std::string>();
  m.source = j.at("source").get<std::string>();
  m.rho0 = j.at("density").get<double>();
  m.shear_modulus = j.at("shear_modulus").get<double>();
  m.eos = {j.at("eos_c0").get<double>(), j.at("eos_S").get<double>(),
           j.at("eos_gamma0").get<double>()};
  m.specific_heat = j.at("specific_heat").get<double>();
  m.T_ref = j.at("reference_temperature").get<double>();
  m.T_melt = j.at("melting_temperature").get<double>();
  m.taylor_quinney = j.at("taylor_quinney").get<double>();
  // Records written before heat conduction existed are adiabatic.
  m.thermal_conductivity = j.value("thermal_conductivity", 0.0);
  m.jc = {j.at("jc_A").get<double>(), j.at("jc_B").get<double>(), j.at("jc_n").get<double>(),
          j.at("jc_C").get<double>(), j.at("jc_m").get<double>(),
          j.at("jc_reference_strain_rate").get<double>()};
  m.damage = {j.at("damage_d1").get<double>(), j.at("damage_d2").get<double>(),
              j.at("damage_d3").get<double>(), j.at("damage_d4").get<double>(),
              j.at("damage_d5").get<double>()};
  return m;
}

/// A whole number in [lo, hi] under `key`: 8.9 is not a resolution, and 1e10
/// does not wrap to -2147483648.
long long whole_at(const json& j, const char* key, long long lo, long long hi) {
  const json& v = j.at(key);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
    throw std::runtime_error(std::string(key) + " is not a whole number in [" + std::to_string(lo) +
                             ", " + std::to_string(hi) + "]");
  return v.get<long long>();
}

/// A string under `key` that names a directory part or table cell safely:
/// printable, no path separator, no table separator, at most `max` long.
std::string name_at(const json& j, const char* key, std::size_t max = 200) {
  const std::string s = j.at(key).get<std::string>();
  const bool printable = std::all_of(s.begin(), s.end(), [](char ch) {
    return static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f && ch != '/' && ch != '|';
  });
  if (s.size() > max || !printable)
    throw std::runtime_error(std::string(key) + " holds a control character, '/' or '|', or is too long");
  return s;
}


json validity_json(const Validity& v) {
  return json{{"initial_energy", v.initial_energy},
              {"rebound_energy", v.rebound_energy},
              {"energy_error_over_rebound", std::isfinite(v.energy_error_over_rebound)
                                                ? json(v.energy_error_over_rebound)
                                                : json(nullptr)},  // no rebound
              {"interpenetration_m", v.interpenetration_m},
              {"tangle_depth_m", v.tangle_depth_m},
              {"tangled_points", v.tangled_points},
              {"tangled", v.tangled()},
              {"lost_top_points", v.lost_top_points},
              {"crater_lost", v.crater_lost()}};
}

Validity validity_from_json(const json& j) {
  Validity v;
  v.initial_energy = j.at("initial_energy").get<double>();
  v.rebound_energy = j.at("rebound_energy").get<double>();
  const json& ratio = j.at("energy_error_over_rebound");
  v.energy_error_over_rebound =
      ratio.is_null() ? std::numeric_limits<double>::infinity() : ratio.get<double>();
  v.interpenetration_m = j.at("interpenetration_m").get<double>();
  v.tangle_depth_m = j.at("tangle_depth_m").get<double>();
  v.tangled_points = whole_at(j, "tangled_points", 0, std::numeric_limits<long long>::max());
  v.lost_top_points = whole_at(j, "lost_top_points", 0, std::numeric_limits<long long>::max());
  // The verdicts are written for the tables; the counts decide them.
  if (j.at("tangled").get<bool>() != v.tangled() || j.at("crater_lost").get<bool>() != v.crater_lost())
    throw std::runtime_error("validity: a verdict disagrees with its count");
  return v;
}

}  // namespace

json to_json(const ResultRecord& r) {
  const auto& e = r.energy;
  const auto& p = r.provenance;
  json out = json{
      {"method", r.method},
      {"case", r.case_name},
      {"velocity_m_s", r.velocity_m_s},
      {"resolution", r.resolution},
      {"cohesion", r.cohesion},
      {"status", r.status},
      {"cor", r.cor},
      {"bonded", r.bonded},
      {"rebound_velocity_m_s", r.rebound_velocity_m_s},
      {"flattening_ratio", r.flattening_ratio},
      {"foot_radius_m", r.foot_radius_m},
      {"final_length_m", r.final_length_m},
      {"crater_depth_m", r.crater_depth_m},
      {"penetration_depth_m", r.penetration_depth_m},
      {"max_temperature_K", r.max_temperature_K},
      {"max_eqps", r.max_eqps},
      {"contact_time_s", r.contact_time_s},
      {"energy",
       {{"kinetic", e.kinetic},
        {"internal", e.internal},
        {"plastic", e.plastic},
        {"thermal", e.thermal},
        {"viscous", e.viscous},
        {"contact", e.contact},
        {"cohesive", e.cohesive},
        {"total_error_rel", e.total_error_rel}}},
      {"n_points", r.n_points},
      {"n_steps", r.n_steps},
      {"wall_s", r.wall_s},
      {"point_steps_per_s", r.point_steps_per_s},
      {"provenance",
       {{"csbench_version", p.csbench_version},
        {"git_commit", p.git_commit},
        {"build_type", p.build_type},
        {"compiler", p.compiler},
        {"threads", p.threads},
        {"ranks", p.ranks},
        {"deck_sha256", p.deck_sha256},
        {"started_utc", p.started_utc},
        {"materials", [&p] {
           json a = json::array();
           for (const auto& m : p.materials) a.push_back(material_json(m));
           return a;
         }()}}},
  };
  if (r.validity) out["validity"] = validity_json(*r.validity);
  return out;
}

ResultRecord result_from_json(const json& j) {
  // What names directories and table rows is checked, not trusted: a record
  // is read back by sweeps and compare, and may have been edited.
  ResultRecord r;
  r.method = j.at("method").get<std::string>();
  if (r.method != "sph" && r.method != "fem") throw std::runtime_error("method is neither sph nor fem");
  r.case_name = name_at(j, "case", 64);
  r.velocity_m_s = j.at("velocity_m_s").get<double>();
  if (!(r.velocity_m_s > 0.0)) throw std::runtime_error("velocity_m_s is not > 0");
  r.resolution = static_cast<int>(whole_at(j, "resolution", 4, 100000));
  r.cohesion = j.at("cohesion").get<bool>();
  r.status = j.at("status").get<std::string>();
  r.cor = j.at("cor").get<double>();
  r.bonded = j.at("bonded").get<bool>();
  r.rebound_velocity_m_s = j.at("rebound_velocity_m_s").get<double>();
  r.flattening_ratio = j.at("flattening_ratio").get<double>();
  // Records written before the rod metrics existed read them as 0.
  r.foot_radius_m = j.value("foot_radius_m", 0.0);
  r.final_length_m = j.value("final_length_m", 0.0);
  r.crater_depth_m = j.at("crater_depth_m").get<double>();
  r.penetration_depth_m = j.at("penetration_depth_m").get<double>();
  r.max_temperature_K = j.at("max_temperature_K").get<double>();
  r.max_eqps = j.at("max_eqps").get<double>();
  r.contact_time_s = j.at("contact_time_s").get<double>();
  const json& e = j.at("energy");
  r.energy = {e.at("kinetic").get<double>(),  e.at("internal").get<double>(),
              e.at("plastic").get<double>(),  e.at("thermal").get<double>(),
              e.at("viscous").get<double>(),  e.at("contact").get<double>(),
              e.at("cohesive").get<double>(), e.at("total_error_rel").get<double>()};
  if (j.contains("validity")) r.validity = validity_from_json(j.at("validity"));
  r.n_points = whole_at(j, "n_points", 0, std::numeric_limits<long long>::max());
  r.n_steps = whole_at(j, "n_steps", 0, std::numeric_limits<long long>::max());
  r.wall_s = j.at("wall_s").get<double>();
  r.point_steps_per_s = j.at("point_steps_per_s").get<double>();
  const json& p = j.at("provenance");
  r.provenance = {p.at("git_commit").get<std::string>(),
                  p.at("build_type").get<std::string>(),
                  p.at("compiler").get<std::string>(),
                  static_cast<int>(whole_at(p, "threads", 0, 1 << 20)),
                  static_cast<int>(whole_at(p, "ranks", 0, 1 << 20)),
                  p.at("deck_sha256").get<std::string>(),
                  p.at("started_utc").get<std::string>(),
                  {},
                  p.value("csbench_version", std::string())};  // none before 0.27
  if (!r.provenance.deck_sha256.empty() && !is_sha256_hex(r.provenance.deck_sha256))
    throw std::runtime_error("provenance.deck_sha256 is not a SHA-256 (64 hex digits)");
  // Records written before the materials were copied in have none.
  if (p.contains("materials"))
    for (const auto& m : p.at("materials")) r.provenance.materials.push_back(material_from_json(m));
  return r;
}

void write_result(const ResultRecord& r, const std::filesystem::path& file) {
  write_text_atomically(file, to_json(r).dump(2) + "\n");  // never a half-written record
}

ResultRecord read_result(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    return result_from_json(json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not a csbench record (" + e.what() + ")");
  }
}

bool is_complete_run(const std::filesystem::path& run_dir) {
  const std::filesystem::path summary = run_dir / "summary.json";
  try {
    return std::filesystem::exists(summary) && read_result(summary).ok();
  } catch (const std::exception&) {
    return false;  // unreadable: not complete
  }
}

bool is_kept_aside(const std::filesystem::path& dir) {
  const std::string name = dir.filename().string();
  const auto ends_with = [&](const std::string& tail) {
    return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  return ends_with(".partial") || ends_with(".failed") || name.find(".stale-") != std::string::npos;
}

bool is_run_of(const ResultRecord& r, const RunIdentity& id) {
  return RunIdentity{r.method, r.provenance.deck_sha256, r.velocity_m_s, r.resolution,
                     r.cohesion} == id;
}

std::filesystem::path write_run_summary(const ResultRecord& r, const std::filesystem::path& run_dir) {
  const std::filesystem::path file =
      !r.ok() && is_complete_run(run_dir) ? run_dir / "summary_failed.json" : run_dir / "summary.json";
  write_result(r, file);
  return file;
}

const char* csbench_version() { return CS_VERSION; }

Provenance current_provenance(const std::string& deck_sha256) {
  Provenance p;
  p.csbench_version = CS_VERSION;
  p.git_commit = CS_GIT_COMMIT;
  p.build_type = CS_BUILD_TYPE;
  p.compiler = CS_COMPILER;
  p.threads = omp_get_max_threads();
  p.ranks = 1;
  p.deck_sha256 = deck_sha256;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  p.started_utc = buf;
  return p;
}

}  // namespace cs::io
