// When a particle loop is worth an OpenMP team: below a few thousand items the
// fork/join of a parallel region (and, on a loaded machine, a descheduled
// team member) costs more than the loop. Results do not depend on it, nor on
// how a loop is split between threads: every loop gathers per particle and
// reduces only with min/max or integer sums.
#pragma once

namespace cs::sph {

inline bool worth_parallel(long long items) { return items >= 1024; }

// The pair passes (velocity gradient, momentum, XSPH) are split dynamically,
// in chunks of pair_pass_chunk(n) particles: the particle and the impact zone
// (plastic points, compressed neighbourhoods, Newton returns) lie in one part
// of the index range, which a static split gave to one thread (r = 40, 2
// threads: 1.44× faster than static). 256 particles a chunk from about 16 000
// particles up; smaller problems get 64 chunks or more (at least 32 particles
// each), so that a thread that wakes late still finds work: the 1 647-particle
// peer deck had only 7 chunks of 256.
inline int pair_pass_chunk(long long items) {
  constexpr long long kLargest = 256, kSmallest = 32, kChunksAtLeast = 64;
  const long long chunk = items / kChunksAtLeast;
  return static_cast<int>(chunk < kSmallest ? kSmallest : chunk > kLargest ? kLargest : chunk);
}

}  // namespace cs::sph
