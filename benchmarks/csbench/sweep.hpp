// Velocity sweeps: every combination of method × cohesion ×
// resolution × velocity into its own run directory, optional bisection of the
// rebound ↔ deposit transitions, sweep.csv and sweep.json. The disk is the one
// source of truth: a run counts as done when its summary.json says "ok", so a
// restarted sweep redoes only missing or failed runs, and MPI ranks share
// results only through the files each of them writes alone.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/io/result_record.hpp"
#include "mpi_context.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cs::bench {

/// One curve of a sweep: runs that differ only in velocity.
struct SweepSeries {
  std::string method;
  int resolution = 0;
  bool cohesion = false;
};

/// A rebound ↔ deposit change of outcome between two velocities.
struct Transition {
  SweepSeries series;
  std::string kind;        ///< "critical" (rebound → deposit) or "maximum" (deposit → rebound)
  double lo = 0.0, hi = 0.0;  ///< bracket [m/s]: outcome at lo differs from outcome at hi
  std::string note;        ///< why a bracket could not be narrowed further, if so
  double estimate() const { return 0.5 * (lo + hi); }
};

struct SweepOptions {
  std::vector<std::string> methods{"sph"};
  std::vector<double> velocities;      ///< empty: the deck's [impact] velocities
  std::vector<bool> cohesion{false};
  std::vector<int> resolutions;        ///< empty: the deck's resolution
  bool refine = false;
  double bracket_width = 10.0;         ///< refine until hi − lo ≤ this [m/s]
  std::filesystem::path out_dir;
  int threads = 0;                     ///< OpenMP threads per run; 0 = cores / ranks
  bool force = false;                  ///< run beyond the size limits (cs/impact/run_size.hpp)
  double checkpoint_every = 0.0;       ///< [s] between run checkpoints; 0 = none (a killed run starts over)
};

struct SweepOutcome {
  std::vector<io::ResultRecord> records;  ///< sorted by method, cohesion, resolution, velocity
  std::vector<Transition> transitions;
  int runs_executed = 0;                  ///< by all ranks in this invocation
  int runs_skipped = 0;                   ///< already complete on disk
};

SweepOutcome run_sweep(const deck::Case& c, const SweepOptions& opt, const MpiContext& mpi);

/// Throws check_runnable's one located line for the first grid point of the
/// sweep that would be refused, so that a bad grid runs nothing.
void check_grid(const deck::Case& c, const SweepOptions& opt);

/// Transitions of each series found in `records` (failed runs ignored).
std::vector<Transition> find_transitions(const std::vector<io::ResultRecord>& records);

/// Writes sweep.csv and sweep.json into opt.out_dir (atomically).
void write_sweep_tables(const deck::Case& c, const SweepOptions& opt, const SweepOutcome& out);

/// "500:1000:50" or "500,650,700" (units allowed: "0.5 km/s:1 km/s:50").
/// Throws std::invalid_argument for an empty list, a duplicate, a value that
/// is not a velocity, or a range of more than deck::kMaxRangeValues.
std::vector<double> parse_velocity_list(const std::string& text);

/// "12,20,40": whole numbers >= 4, each once.
std::vector<int> parse_resolution_list(const std::string& text);

}  // namespace cs::bench
