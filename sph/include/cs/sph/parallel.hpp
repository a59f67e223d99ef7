// When a particle loop is worth an OpenMP team: below a few thousand items the
// fork/join of a parallel region (and, on a loaded machine, a descheduled
// team member) costs more than the loop. Results do not depend on it, nor on
// how a loop is split between threads: every loop gathers per particle and
// reduces only with min/max or integer sums.
#pragma once

namespace cs::sph {

inline bool worth_parallel(long long items) { return items >= 1024; }

// The two pair passes are split dynamically in chunks of this many particles:
// the particle and the impact zone (plastic points, compressed neighbourhoods,
// Newton returns) lie in one part of the index range, which a static split
// gave to one thread (r = 40, 2 threads: 1.44× faster than static).
inline constexpr int kPairPassChunk = 256;

}  // namespace cs::sph
