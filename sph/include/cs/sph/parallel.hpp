// When a particle loop is worth an OpenMP team: below a few thousand items the
// fork/join of a parallel region (and, on a loaded machine, a descheduled
// team member) costs more than the loop. Results do not depend on it, nor on
// how a loop is split between threads: every loop gathers per particle and
// reduces only with min/max or integer sums.
#pragma once

#include <omp.h>

namespace cs::sph {

inline bool worth_parallel(long long items) { return items >= 1024; }

// The pair passes (velocity gradient, momentum, XSPH) take their split from
// set_pair_pass_schedule(n) (their loops say schedule(runtime)):
//  - from kDynamicFrom particles up, dynamically in chunks of kDynamicChunk:
//    the particle and the impact zone (plastic points, compressed
//    neighbourhoods, Newton returns) lie in one part of the index range, which
//    a static split gives to one thread (seed case, 780 m/s, 2 threads: r = 30
//    dynamic 2.76–2.83 M particle-steps/s against static 2.61–2.65; r = 40
//    1.44× in session 11);
//  - below it, statically, one contiguous part per thread: each thread reads in
//    the next pass what it wrote in the last, while a dynamic split hands half
//    the particles to the other core every pass. That costs little when the
//    two cores share a cache and much when they do not: this host's vCPUs
//    move between a cache-line round trip of about 100 ns and about 450 ns
//    (bench_core_to_core_latency),
//    and at 450 ns the 1 647-particle peer deck took 10.5 s dynamic against
//    6.5 s static (r = 12: 1.93 against 2.45 M/s); at 100 ns the two are within
//    2–7 %.
// Results are the same bits for either split (every pass gathers per particle).
constexpr long long kDynamicFrom = 16000;
constexpr int kDynamicChunk = 256;  // particles; from kDynamicFrom up at least 62 chunks

inline void set_pair_pass_schedule(long long items) {
  if (items < kDynamicFrom)
    omp_set_schedule(omp_sched_static, 0);
  else
    omp_set_schedule(omp_sched_dynamic, kDynamicChunk);
}

}  // namespace cs::sph
