// Progress of a long run on stderr: a self-overwriting line (step, simulated
// time, ETA) on a terminal, plain log lines every 10 % of the run otherwise.
#pragma once

#include <chrono>

namespace cs::sph {

class ProgressDisplay {
public:
  ProgressDisplay(bool enabled, double end_time);
  void update(long long step, double time, double dt);
  void finish(long long step, double time);

private:
  bool enabled_, terminal_;
  double end_time_;
  int next_decile_ = 1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace cs::sph
