// Progress of a long run on stderr: a self-overwriting line (step, simulated
// time, Δt, ETA) on a terminal, plain log lines every 10 % of the run
// otherwise (no carriage returns in logs).
#pragma once

#include <chrono>
#include <string>

namespace cs::impact {

class ProgressDisplay {
public:
  /// `method` prefixes each line ("sph", "fem").
  ProgressDisplay(std::string method, bool enabled, double end_time);
  void update(long long step, double time, double dt);
  void finish(long long step, double time);

private:
  std::string method_;
  bool enabled_, terminal_;
  double end_time_;
  int next_decile_ = 1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace cs::impact
