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
  double points = 0.0;        ///< both bodies on a uniform lattice of spacing D / resolution
  double steps = 0.0;         ///< explicit steps to max_end_time at a CFL-limited time step
  double memory_bytes = 0.0;  ///< points × the method's bytes per point
  double output_bytes = 0.0;  ///< frames and series on disk
  double point_steps() const { return points * steps; }
};

/// Limits a run must stay within unless forced (`csbench run/sweep --force`).
struct RunLimits {
  double memory_bytes = 0.0;  ///< half this machine's physical memory
  double point_steps = 1e12;  ///< about a week at 1.6 M point-steps/s (sph/README.md)
  double output_bytes = 0.0;  ///< free space where the run writes (0: not checked)
};

/// Bytes of memory per estimated point, all state and scratch included.
/// Measured as the growth of peak RSS between r = 20 and r = 40 (seed case,
/// 2 ns, no frames, /usr/bin/time -f %M): SPH 82.6 MB for 60 163 more
/// particles, 1.37 kB each; FEM 5.1 MB for 3 676 more elements, 1.4 kB each,
/// on a graded mesh with about 14 times fewer elements than the uniform
/// lattice the estimate counts. Both are rounded up to 2 kB per point.
inline constexpr double kSphBytesPerPoint = 2000.0;
inline constexpr double kFemBytesPerPoint = 2000.0;

RunSize estimate_run_size(const deck::Case& c, const io::RunRequest& req, double bytes_per_point);

/// The limits of this machine for a run writing into `out_dir`.
RunLimits machine_limits(const io::RunRequest& req);

/// Empty when `size` is within `limits`; otherwise the one-line reason,
/// naming the deck value to change and the `--force` escape.
std::string exceeds(const RunSize& size, const RunLimits& limits);

}  // namespace cs::impact
