// How big a run is, estimated from the deck before anything is allocated:
// points, steps, memory and output. A deck value (resolution = 100000, an
// end time of a second) must give a one-line refusal, not 3 GB of allocation
// and a bad_alloc, or a run that would take a year. Both solvers are bounded
// by the same estimate; each says how many bytes one of its points holds.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/io/run_request.hpp"

#include <string>

namespace cs::impact {

struct RunSize {
  double points = 0.0;        ///< both bodies on a uniform lattice of spacing D / resolution,
                              ///< at least one row and column each
  double steps = 0.0;         ///< explicit steps to max_end_time at the method's time step
  std::string step_key;       ///< the deck key that made the step smaller than the default's
  double memory_bytes = 0.0;  ///< points × the method's bytes per point
  double output_bytes = 0.0;  ///< frames and series on disk
  double point_steps() const { return points * steps; }
};

/// Limits a run must stay within unless forced (`csbench run/sweep --force`).
struct RunLimits {
  double memory_bytes = 0.0;  ///< half this machine's physical memory
  double point_steps = 1e12;  ///< about a week at 1.6 M point-steps/s (sph/README.md)
  double output_bytes = -1.0;  ///< free space where the run writes (< 0: not known)
};

/// Bytes of memory per estimated point, all state and scratch included.
/// Measured as the growth of peak RSS between r = 20 and r = 40 (seed case,
/// 2 ns, no frames, /usr/bin/time -f %M): SPH 82.6 MB for 60 163 more
/// particles, 1.37 kB each; FEM 5.1 MB for 3 676 more elements, 1.4 kB each,
/// on a graded mesh with about 14 times fewer elements than the uniform
/// lattice the estimate counts. Both are rounded up to 2 kB per point.
inline constexpr double kSphBytesPerPoint = 2000.0;
inline constexpr double kFemBytesPerPoint = 2000.0;

/// How a method's time step relates to the lattice it builds: the estimate
/// takes Δt = courant × dx / (c_L + v), or the method's fixed step, and at
/// most the diffusion limit 0.1 dx² ρ c_p / k when heat conducts (both
/// solvers' own limits are at least this: sph heat_conduction.cpp ζ = 0.1
/// with h = 1.3 dx, fem time_step.cpp). Each method gives its own from its
/// options (sph::step_model, fem::step_model), so that a deck's cfl = 1e-300
/// counts the steps it will take.
struct StepModel {
  double bytes_per_point = 0.0;
  double courant = 0.2;         ///< at most the method's CFL number × its h / dx
  double fixed_time_step = 0.0; ///< > 0: the method takes this step
  std::string step_key;         ///< the key of a step below the default's ("sph.cfl"), or empty
};

/// The smallest Courant factor a default method gives (both solvers' CFL
/// numbers and smoothing lengths give a larger one: sph_options, fem_options).
inline constexpr double kCourantLowerBound = 0.2;

RunSize estimate_run_size(const deck::Case& c, const io::RunRequest& req, const StepModel& model);

/// Why a run is refused before it starts: the deck key to change (its
/// dotted name, for deck::error_at) and the reason; empty when it may run.
struct Refusal {
  std::string key, why;
  bool empty() const { return why.empty(); }
};

/// Refuses a body thinner than two lattice spacings at the request's
/// resolution: it cannot be represented (an SPH body of one row, an FEM
/// mesh of crushed elements).
Refusal unresolvable_body(const deck::Case& c, const io::RunRequest& req);

/// The limits of this machine for a run writing into `out_dir`.
RunLimits machine_limits(const io::RunRequest& req);

/// Empty when `size` is within `limits`; otherwise the deck key that sets
/// the exceeded quantity and the one-line reason with the `--force` escape.
Refusal exceeds(const RunSize& size, const RunLimits& limits);

}  // namespace cs::impact
