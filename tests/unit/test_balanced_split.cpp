// The split of the per-step loops between threads (cs/parallel/balanced_split.hpp:
// the SPH pair passes, the FEM element loop): the parts tile the index range,
// are cut by the running cost, and the shares move towards the threads'
// measured rates. Results do not depend on the split (the bitwise 1-vs-2-thread
// tests of both solvers); these tests check that the parts are what the split
// promises.
#include "cs/parallel/balanced_split.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <utility>
#include <vector>

namespace {

using cs::parallel::BalancedSplit;

// The parts of a team of `threads`, as its members see them.
std::vector<std::pair<long long, long long>> parts(const BalancedSplit& s, long long n, int threads) {
  std::vector<std::pair<long long, long long>> out(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  out[static_cast<std::size_t>(omp_get_thread_num())] = s.mine(n);
  return out;
}

// The split of n items in a team of two, as its members see it: [0, cut) and [cut, n).
void expect_two_parts(const BalancedSplit& s, long long n, long long cut) {
  const auto p = parts(s, n, 2);
  EXPECT_EQ(p[0], std::make_pair(0LL, cut));
  EXPECT_EQ(p[1], std::make_pair(cut, n));
}

TEST(BalancedSplit, PartsTileTheRangeInOrder) {
  BalancedSplit s;
  const long long n = 1001;
  for (int threads : {2, 3}) {
    s.rebuild(n, threads, [](long long i) { return 1 + i % 7; });
    const auto p = parts(s, n, threads);
    ASSERT_EQ(static_cast<int>(p.size()), threads);
    EXPECT_EQ(p.front().first, 0);
    EXPECT_EQ(p.back().second, n);
    for (std::size_t t = 1; t < p.size(); ++t) EXPECT_EQ(p[t].first, p[t - 1].second);
  }
  EXPECT_EQ(s.mine(n), std::make_pair(0LL, n));  // outside a team: all of it
}

// Cost 10 for the first 50 items and 1 for the next 50: total 550, half 275,
// crossed at item 28 (running sum 280; 270 before it).
TEST(BalancedSplit, CutWhereTheRunningCostCrossesTheShare) {
  BalancedSplit s;
  s.rebuild(100, 2, [](long long i) { return i < 50 ? 10 : 1; });
  expect_two_parts(s, 100, 28);
}

// Thread 0 does its cost twice as fast as thread 1: each rebuild moves its
// share a quarter of the way towards 2/3, 0.5 → 0.541 7 after one pass, and
// within 1e-3 of 2/3 after 30 (0.75^30 · 1/6 = 3e-5).
TEST(BalancedSplit, SharesFollowTheMeasuredRates) {
  BalancedSplit s;
  const long long n = 12000;
  s.rebuild(n, 2, [](long long) { return 1; });
  auto measure = [&] {
#pragma omp parallel num_threads(2)
    {
      const auto [b, e] = s.mine(n);
      const double seconds = static_cast<double>(e - b) * (omp_get_thread_num() == 0 ? 1.0 : 2.0);
      s.record(b, e, seconds);
    }
  };
  measure();
  s.rebuild(n, 2, [](long long) { return 1; });
  EXPECT_NEAR(static_cast<double>(parts(s, n, 2)[0].second) / n, 0.75 * 0.5 + 0.25 * 2.0 / 3.0,
              1.0 / n);
  for (int k = 0; k < 30; ++k) {
    measure();
    s.rebuild(n, 2, [](long long) { return 1; });
  }
  EXPECT_NEAR(static_cast<double>(parts(s, n, 2)[0].second) / n, 2.0 / 3.0, 1e-3);
  // A pass without measurements leaves the shares as they are.
  const auto before = parts(s, n, 2);
  s.rebuild(n, 2, [](long long) { return 1; });
  EXPECT_EQ(parts(s, n, 2), before);
}

// A team of another size than the shares were made for gets equal parts.
TEST(BalancedSplit, OtherTeamSizeGetsEqualParts) {
  BalancedSplit s;
  s.rebuild(90, 3, [](long long i) { return i < 10 ? 100 : 1; });
  expect_two_parts(s, 90, 45);
}

}  // namespace
