// The round trip of one cache line between two cores: two threads, pinned to
// CPU A and CPU B, hand a counter back and forth (each waits for the other's
// store). It is what a pair pass pays for every neighbour a thread reads that
// the other thread wrote in the pass before (sph/include/cs/sph/parallel.hpp):
// about 100 ns on cores that share a cache, several hundred where they do not.
//   bench_core_to_core_latency [CPU_A CPU_B] [ROUND_TRIPS]   (default 0 1 2000000)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

std::atomic<long> token{0};

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 2 ? std::atoi(argv[1]) : 0, b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long n = argc > 3 ? std::atol(argv[3]) : 2000000;
  bool pinned_b = true;
  std::thread other([&] {
    pinned_b = pin(b);
    for (long i = 0; i < n; ++i) {
      while (token.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      token.store(2 * i + 2, std::memory_order_release);
    }
  });
  if (!pin(a) || !pinned_b) std::fprintf(stderr, "core_to_core_latency: could not pin to CPU %d and %d\n", a, b);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    token.store(2 * i + 1, std::memory_order_release);
    while (token.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  std::printf("cache-line round trip CPU %d <-> CPU %d: %.0f ns\n", a, b, s / static_cast<double>(n) * 1e9);
  return 0;
}
