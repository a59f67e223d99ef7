#include "cs/impact/progress_display.hpp"

#include <cstdio>
#include <unistd.h>

namespace cs::impact {

ProgressDisplay::ProgressDisplay(std::string method, bool enabled, double end_time)
    : method_(std::move(method)), enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0),
      end_time_(end_time), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressDisplay::update(long long step, double time, double dt) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = time / end_time_;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
    last_ = now;
    std::fprintf(stderr, "\r%s: step %lld  t = %.2f / %.2f ns  dt = %.3g ps  ETA %.0f s   ",
                 method_.c_str(), step, time * 1e9, end_time_ * 1e9, dt * 1e12, eta);
    std::fflush(stderr);
  } else if (fraction * 10.0 >= next_decile_) {
    // The next decile after this one, in one step: a run far past its end
    // time (fraction ~1e290) must not count its way there.
    next_decile_ = fraction < 1.0 ? static_cast<int>(fraction * 10.0) + 1 : 11;
    std::fprintf(stderr, "%s: step %lld t = %.2f / %.2f ns dt = %.3g ps elapsed %.1f s ETA %.0f s\n",
                 method_.c_str(), step, time * 1e9, end_time_ * 1e9, dt * 1e12, elapsed, eta);
  }
}

void ProgressDisplay::finish(long long step, double time) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s: done, %lld steps, t = %.2f ns, %.1f s\n", terminal_ ? "\n" : "",
               method_.c_str(), step, time * 1e9, elapsed);
}

}  // namespace cs::impact
