// Velocity sweeps: planning, execution across ranks, refinement, tables.
#include "sweep.hpp"

#include "cs/deck/deck_reader.hpp"
#include "cs/impact/impact_run.hpp"
#include "cs/io/text_output.hpp"
#include "output_dir.hpp"
#include "solver_dispatch.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace cs::bench {
namespace {

struct SweepPoint {
  SweepSeries series;
  double velocity = 0.0;
};

std::filesystem::path run_dir(const SweepOptions& opt, const SweepPoint& p) {
  return opt.out_dir / run_name(p.series.method, p.velocity, p.series.resolution, p.series.cohesion);
}

/// What run_method gets for `p` (threads and progress are the executor's).
io::RunRequest point_request(const SweepOptions& opt, const SweepPoint& p) {
  io::RunRequest req;
  req.velocity = p.velocity;
  req.resolution = p.series.resolution;
  req.cohesion = p.series.cohesion;
  req.out_dir = run_dir(opt, p);
  req.force = opt.force;
  req.checkpoint_every = opt.checkpoint_every;
  return req;
}

io::RunIdentity identity(const deck::Case& c, const SweepOptions& opt, const SweepPoint& p) {
  return impact::run_identity(p.series.method, c, point_request(opt, p));
}

/// A complete record written before the record carried its validity verdict
/// (csbench 0.27 and older) cannot stand in a table: it is run again.
bool lacks_validity(const io::ResultRecord& r) { return r.ok() && !r.validity; }

/// The record on disk for `p`, if its summary.json exists, parses and was
/// run with this deck and request (a record of another deck is not `p`'s).
bool load_record(const deck::Case& c, const SweepOptions& opt, const SweepPoint& p,
                 io::ResultRecord& r) {
  const auto file = run_dir(opt, p) / "summary.json";
  if (!std::filesystem::exists(file)) return false;
  try {
    r = io::read_result(file);
    return io::is_run_of(r, identity(c, opt, p)) && !lacks_validity(r);
  } catch (const std::exception&) {
    return false;
  }
}

/// A complete run of another deck (or request) in `p`'s directory is stale:
/// it moves aside to <dir>.stale-<its deck hash>, so that `p` runs afresh
/// and nothing already written is lost.
void set_aside_if_stale(const deck::Case& c, const SweepOptions& opt, const SweepPoint& p) {
  const auto dir = run_dir(opt, p);
  io::ResultRecord r;
  try {
    r = io::read_result(dir / "summary.json");
  } catch (const std::exception&) {
    return;  // no record, or an unreadable one: nothing complete to keep
  }
  const bool old_record = lacks_validity(r);
  if (!r.ok() || (io::is_run_of(r, identity(c, opt, p)) && !old_record)) return;
  const auto aside = std::filesystem::path(
      dir.string() + ".stale-" + r.provenance.deck_sha256.substr(0, 12));
  remove_output_dir(aside, OutputKind::run);
  std::filesystem::rename(dir, aside);
  std::fprintf(stderr, "sweep: %s holds %s; moved to %s\n", dir.string().c_str(),
               old_record ? "a record without a validity verdict (csbench 0.27 or older)"
                          : "a run of another deck or request",
               aside.filename().string().c_str());
}

std::string describe(const SweepPoint& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s v=%g m/s r=%d cohesion %s", p.series.method.c_str(),
                p.velocity, p.series.resolution, p.series.cohesion ? "on" : "off");
  return buf;
}

std::string format_duration(double s) {
  char buf[32];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", std::floor(s / 3600), std::fmod(s / 60, 60));
  return buf;
}

/// Runs the points of `todo` that are not complete on disk, shared round-robin
/// over the ranks; then every rank reads every record back from disk.
class Executor {
public:
  Executor(const deck::Case& c, const SweepOptions& opt, const MpiContext& mpi, SweepOutcome& out)
      : case_(c), opt_(opt), mpi_(mpi), out_(out) {}

  void execute(const std::vector<SweepPoint>& todo, const char* stage) {
    std::vector<SweepPoint> pending;
    for (const auto& p : todo) {
      io::ResultRecord r;
      if (load_record(case_, opt_, p, r) && r.ok()) ++out_.runs_skipped;
      else pending.push_back(p);
    }
    mpi_.barrier();  // every rank has decided what is pending before anyone writes
    const int threads = opt_.threads > 0 ? opt_.threads
                                         : std::max(1, omp_get_num_procs() / mpi_.size());
    int mine = 0;
    for (std::size_t i = 0; i < pending.size(); ++i)
      if (static_cast<int>(i % mpi_.size()) == mpi_.rank()) ++mine;
    int done = 0;
    double spent = 0.0;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (static_cast<int>(i % mpi_.size()) != mpi_.rank()) continue;
      const SweepPoint& p = pending[i];
      io::RunRequest req = point_request(opt_, p);
      req.progress = mpi_.size() == 1 && isatty(STDERR_FILENO);
      req.threads = threads;
      std::fprintf(stderr, "sweep %s [rank %d: %d/%d]: %s ...\n", stage, mpi_.rank(), done + 1,
                   mine, describe(p).c_str());
      const auto t0 = std::chrono::steady_clock::now();
      set_aside_if_stale(case_, opt_, p);
      const io::ResultRecord r = run_method(p.series.method, case_, req);
      spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++done;
      ++out_.runs_executed;
      const double eta = spent / done * (mine - done);
      std::fprintf(stderr, "sweep %s [rank %d: %d/%d]: %s -> %s%s, COR %.3f (%s; ETA %s)\n",
                   stage, mpi_.rank(), done, mine, describe(p).c_str(), r.status.c_str(),
                   r.ok() ? (r.bonded ? ", bonded" : ", rebound") : "", r.cor,
                   format_duration(r.wall_s).c_str(), format_duration(eta).c_str());
    }
    mpi_.barrier();  // all records of this stage are on disk
  }

private:
  const deck::Case& case_;
  const SweepOptions& opt_;
  const MpiContext& mpi_;
  SweepOutcome& out_;
};

std::vector<SweepSeries> plan_series(const deck::Case& c, const SweepOptions& opt) {
  std::vector<SweepSeries> s;
  const std::vector<int> res =
      opt.resolutions.empty() ? std::vector<int>{c.simulation.resolution} : opt.resolutions;
  for (const auto& m : opt.methods)
    for (bool coh : opt.cohesion)
      for (int r : res) s.push_back({m, r, coh});
  return s;
}

}  // namespace

std::vector<double> parse_velocity_list(const std::string& text) {
  std::vector<double> out;
  try {
    if (text.find(':') != std::string::npos) {
      out = deck::parse_quantity_range(text, deck::Dimension::velocity);
    } else {
      std::stringstream ss(text);
      for (std::string p; std::getline(ss, p, ',');)
        out.push_back(deck::parse_quantity(p, deck::Dimension::velocity));
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--velocities: ") + e.what());
  }
  if (out.empty()) throw std::invalid_argument("--velocities '" + text + "' lists no velocity");
  for (double v : out)
    if (!(v > 0.0)) throw std::invalid_argument("--velocities: every velocity must be > 0");
  std::vector<double> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    throw std::invalid_argument("--velocities: " + io::format("%g", *twice) +
                                " m/s is listed twice");
  return out;
}

std::vector<int> parse_resolution_list(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ',');) {
    // Every character a digit: "8x" and "abc" are errors, not 8 and stoi's complaint.
    const bool digits = !p.empty() && p.size() <= 9 &&
                        std::all_of(p.begin(), p.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (!digits) throw std::invalid_argument("--resolutions: '" + p + "' is not a whole number");
    const int r = std::stoi(p);
    if (r < 4) throw std::invalid_argument("--resolutions: " + p + " is below the minimum, 4");
    if (std::find(out.begin(), out.end(), r) != out.end())
      throw std::invalid_argument("--resolutions: " + p + " is listed twice");
    out.push_back(r);
  }
  if (out.empty()) throw std::invalid_argument("--resolutions '" + text + "' lists no resolution");
  return out;
}

std::vector<Transition> find_transitions(const std::vector<io::ResultRecord>& records) {
  std::map<std::tuple<std::string, bool, int>, std::vector<const io::ResultRecord*>> by_series;
  for (const auto& r : records)
    if (r.ok()) by_series[{r.method, r.cohesion, r.resolution}].push_back(&r);
  std::vector<Transition> out;
  for (auto& [key, rs] : by_series) {
    std::sort(rs.begin(), rs.end(),
              [](auto* a, auto* b) { return a->velocity_m_s < b->velocity_m_s; });
    for (std::size_t i = 1; i < rs.size(); ++i) {
      if (rs[i - 1]->bonded == rs[i]->bonded) continue;
      Transition t;
      t.series = {std::get<0>(key), std::get<2>(key), std::get<1>(key)};
      t.kind = rs[i]->bonded ? "critical" : "maximum";
      t.lo = rs[i - 1]->velocity_m_s;
      t.hi = rs[i]->velocity_m_s;
      out.push_back(t);
    }
  }
  return out;
}

namespace {
/// Every grid point of the sweep (before any refinement).
std::vector<SweepPoint> plan_grid(const deck::Case& c, const SweepOptions& opt) {
  const std::vector<double>& velocities = opt.velocities.empty() ? c.impact.velocities : opt.velocities;
  std::vector<SweepPoint> all;
  for (const auto& s : plan_series(c, opt))
    for (double v : velocities) all.push_back({s, v});
  return all;
}
}  // namespace

void check_grid(const deck::Case& c, const SweepOptions& opt) {
  const std::vector<SweepPoint> grid = plan_grid(c, opt);
  if (grid.empty()) throw std::invalid_argument("the sweep has no point to run");
  for (const SweepPoint& p : grid) check_runnable(p.series.method, c, point_request(opt, p));
}

SweepOutcome run_sweep(const deck::Case& c, const SweepOptions& opt, const MpiContext& mpi) {
  SweepOutcome out;
  std::vector<SweepPoint> all = plan_grid(c, opt);
  if (mpi.rank() == 0) mark_output_dir(opt.out_dir, OutputKind::sweep);
  mpi.barrier();

  Executor exec(c, opt, mpi, out);
  exec.execute(all, "grid");

  // Bisection: each round runs the midpoints of every bracket still wider
  // than the target, all series and transitions together (so ranks share
  // the work); a bracket whose midpoint run failed stops there with a note.
  auto collect = [&](const std::vector<SweepPoint>& points) {
    std::vector<io::ResultRecord> rs;
    for (const auto& p : points) {
      io::ResultRecord r;
      if (load_record(c, opt, p, r)) rs.push_back(r);
    }
    return rs;
  };
  std::map<std::tuple<std::string, bool, int, double>, std::string> failed_midpoints;
  for (int round = 1; opt.refine && round <= 20; ++round) {
    std::vector<SweepPoint> midpoints;
    for (const Transition& t : find_transitions(collect(all))) {
      if (t.hi - t.lo <= opt.bracket_width) continue;
      const SweepPoint mid{t.series, 0.5 * (t.lo + t.hi)};
      io::ResultRecord r;
      if (load_record(c, opt, mid, r) && !r.ok() &&
          failed_midpoints.count({t.series.method, t.series.cohesion, t.series.resolution, mid.velocity}))
        continue;  // already tried this round and failed: leave the bracket as it is
      midpoints.push_back(mid);
    }
    if (midpoints.empty()) break;
    exec.execute(midpoints, "refine");
    for (const auto& p : midpoints) {
      io::ResultRecord r;
      if (load_record(c, opt, p, r) && !r.ok())
        failed_midpoints[{p.series.method, p.series.cohesion, p.series.resolution, p.velocity}] = r.status;
    }
    all.insert(all.end(), midpoints.begin(), midpoints.end());
  }

  out.runs_executed = mpi.sum(out.runs_executed);
  out.records = collect(all);
  std::sort(out.records.begin(), out.records.end(), [](const auto& a, const auto& b) {
    return std::make_tuple(a.method, a.cohesion, a.resolution, a.velocity_m_s) <
           std::make_tuple(b.method, b.cohesion, b.resolution, b.velocity_m_s);
  });
  out.records.erase(std::unique(out.records.begin(), out.records.end(),
                                [](const auto& a, const auto& b) {
                                  return std::make_tuple(a.method, a.cohesion, a.resolution, a.velocity_m_s) ==
                                         std::make_tuple(b.method, b.cohesion, b.resolution, b.velocity_m_s);
                                }),
                    out.records.end());
  out.transitions = find_transitions(out.records);
  for (Transition& t : out.transitions) {
    if (t.hi - t.lo <= opt.bracket_width || !opt.refine) continue;
    const auto it = failed_midpoints.find({t.series.method, t.series.cohesion, t.series.resolution,
                                           0.5 * (t.lo + t.hi)});
    if (it != failed_midpoints.end()) t.note = "midpoint run " + it->second;
  }
  return out;
}

void write_sweep_tables(const deck::Case& c, const SweepOptions& opt, const SweepOutcome& out) {
  std::ostringstream csv;
  csv << "method,velocity_m_s,resolution,cohesion,status,cor,bonded,rebound_velocity_m_s,"
         "flattening_ratio,foot_radius_m,final_length_m,crater_depth_m,penetration_depth_m,"
         "max_temperature_K,max_eqps,"
         "contact_time_s,energy_error_rel,n_points,n_steps,wall_s,point_steps_per_s,run_dir\n";
  csv.precision(10);
  for (const auto& r : out.records) {
    const SweepPoint p{{r.method, r.resolution, r.cohesion}, r.velocity_m_s};
    csv << r.method << ',' << r.velocity_m_s << ',' << r.resolution << ','
        << (r.cohesion ? "on" : "off") << ',' << io::csv_field(r.status) << ',' << r.cor << ','
        << (r.bonded ? 1 : 0) << ',' << r.rebound_velocity_m_s << ',' << r.flattening_ratio << ','
        << r.foot_radius_m << ',' << r.final_length_m << ',' << r.crater_depth_m << ',' << r.penetration_depth_m << ',' << r.max_temperature_K << ','
        << r.max_eqps << ',' << r.contact_time_s << ',' << r.energy.total_error_rel << ','
        << r.n_points << ',' << r.n_steps << ',' << r.wall_s << ',' << r.point_steps_per_s << ','
        << io::csv_field(run_dir(opt, p).filename().string()) << '\n';
  }
  nlohmann::json j;
  j["case"] = c.name;
  j["deck"] = c.file.string();
  j["deck_sha256"] = c.sha256;
  j["refine"] = opt.refine;
  j["bracket_width_m_s"] = opt.bracket_width;
  j["records"] = nlohmann::json::array();
  for (const auto& r : out.records) j["records"].push_back(io::to_json(r));
  j["transitions"] = nlohmann::json::array();
  for (const auto& t : out.transitions)
    j["transitions"].push_back({{"method", t.series.method},
                                {"resolution", t.series.resolution},
                                {"cohesion", t.series.cohesion},
                                {"kind", t.kind},
                                {"lo_m_s", t.lo},
                                {"hi_m_s", t.hi},
                                {"estimate_m_s", t.estimate()},
                                {"resolved", t.hi - t.lo <= opt.bracket_width},
                                {"note", t.note}});
  int failed = 0;
  for (const auto& r : out.records) failed += r.ok() ? 0 : 1;
  j["runs_total"] = out.records.size();
  j["runs_failed"] = failed;
  io::write_text_atomically(opt.out_dir / "sweep.csv", csv.str());
  io::write_text_atomically(opt.out_dir / "sweep.json", j.dump(2) + "\n");
}

}  // namespace cs::bench
