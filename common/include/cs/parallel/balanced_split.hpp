// A contiguous, cost-balanced split of a per-step loop between OpenMP threads.
#pragma once

#include <omp.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace cs::parallel {

// The split of a loop over particles or elements that runs every step: one
// contiguous part per thread, the same parts from step to step, sized so that
// the threads finish together (SPH: the pair passes, sph/include/cs/sph/
// parallel.hpp; FEM: the element loop, fem_reference/src/element_kernel.cpp).
//  - Contiguous and lasting, so that each thread reads in the next pass and
//    step what it wrote in the last. A dynamic split hands about half the
//    particles to the other core in every pass; that costs little when the
//    cores share a cache and much when they do not. This host's two vCPUs
//    move between a cache-line round trip of about 100 ns and about 450 ns
//    (bench_core_to_core_latency); at 450 ns the 1 647-particle peer deck took
//    10.5 s with a dynamic split against 6.5 s with an equal static one.
//  - Sized by cost, not count: the particle and the impact zone (compressed
//    neighbourhoods, Newton returns of the plastic points) lie in one part of
//    the index range, and an equal split gives its thread most of the work
//    (SPH seed case r = 30, 780 m/s: 2.61–2.65 M particle-steps/s against
//    2.76–2.83 dynamic). The parts are cut where the running sum of a cost
//    estimate per item crosses each thread's share, and the shares follow
//    each thread's measured rate (cost per second of its part in the last
//    pass, damped), which corrects what the estimate gets wrong (in SPH the
//    two passes weigh the material update and the list length differently)
//    and a vCPU that runs slower than the other.
// Results must not depend on the split: the loops it serves write per item and
// reduce only with min/max or integer sums.
class BalancedSplit {
 public:
  /// Running sums of the estimated cost(i) ≥ 1 for i < n, and the shares for
  /// a team of `threads`: equal for a new team size, else adapted to the rates
  /// the threads measured in the last pass.
  template <class CostOf>
  void rebuild(long long n, int threads, CostOf cost) {
    if (share_.size() != static_cast<std::size_t>(threads)) {
      share_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
      rate_.assign(static_cast<std::size_t>(threads), 0.0);
    }
    prefix_.resize(static_cast<std::size_t>(n) + 1);
    long long sum = 0;
    prefix_[0] = 0;
    for (long long i = 0; i < n; ++i) prefix_[static_cast<std::size_t>(i) + 1] = sum += cost(i);
    adapt();
  }

  /// The calling thread's part [begin, end) of n items (all of them outside a
  /// parallel region or in a team of one).
  std::pair<long long, long long> mine(long long n) const {
    const int threads = omp_get_num_threads();
    if (threads <= 1) return {0, n};
    const int t = omp_get_thread_num();
    return {cut(n, t, threads), cut(n, t + 1, threads)};
  }

  /// Called by each thread after its part, with the time it took.
  void record(long long begin, long long end, double seconds) {
    const int t = omp_get_thread_num();
    if (t < static_cast<int>(rate_.size()) && seconds > 0.0 && fits(end))
      rate_[static_cast<std::size_t>(t)] =
          static_cast<double>(prefix_[static_cast<std::size_t>(end)] -
                              prefix_[static_cast<std::size_t>(begin)]) / seconds;
  }

 private:
  bool fits(long long end) const { return static_cast<std::size_t>(end) < prefix_.size(); }

  // Each thread's share moves a quarter of the way towards its rate's share
  // of the total rate each pass: a few tens of steps to settle, and one slow
  // pass (a descheduled vCPU) moves it little. A share stays above a tenth of
  // the equal one.
  void adapt() {
    double total = 0.0;
    for (double r : rate_) {
      if (!(r > 0.0)) return;  // not measured yet
      total += r;
    }
    const double floor = 0.1 / static_cast<double>(share_.size());
    double sum = 0.0;
    for (std::size_t t = 0; t < share_.size(); ++t) {
      share_[t] = std::max(floor, 0.75 * share_[t] + 0.25 * rate_[t] / total);
      sum += share_[t];
    }
    for (double& s : share_) s /= sum;
    std::fill(rate_.begin(), rate_.end(), 0.0);
  }

  long long cut(long long n, int t, int threads) const {
    if (t >= threads) return n;
    if (t == 0) return 0;
    if (prefix_.size() != static_cast<std::size_t>(n) + 1 || prefix_.back() == 0 ||
        share_.size() != static_cast<std::size_t>(threads))
      return n * t / threads;
    double below = 0.0;
    for (int k = 0; k < t; ++k) below += share_[static_cast<std::size_t>(k)];
    const auto target = static_cast<long long>(below * static_cast<double>(prefix_.back()));
    return std::lower_bound(prefix_.begin(), prefix_.end(), target) - prefix_.begin();
  }

  std::vector<long long> prefix_;
  std::vector<double> share_;  // fraction of the total cost per thread, summing to 1
  std::vector<double> rate_;   // cost per second of each thread's part in the last pass
};

}  // namespace cs::parallel
