// When an impact run is over: one rule for both methods, from the deck's
// [simulation] section (end_time, max_end_time, settle_time).
//
// A run stops once the particle has been separated and moving away from the
// substrate for settle_time (its centre-of-mass velocity is then steady, which
// the COR needs). Past end_time it goes on only while the outcome is
// unresolved (attached but moving away), at most to max_end_time.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/impact_monitor.hpp"

namespace cs::impact {

struct EndRule {
  double end_time = 0.0;      ///< [s]
  double max_end_time = 0.0;  ///< [s], >= end_time
  double settle_time = 0.0;   ///< [s]; 0: always run to end_time

  static EndRule from(const deck::SimulationSpec& s) {
    return {s.end_time, s.max_end_time, s.settle_time};
  }

  /// Settled: separated and moving away (v_n > 0) for settle_time.
  bool settled(double time, const ImpactMonitor& m, double normal_velocity) const {
    return settle_time > 0.0 && normal_velocity > 0.0 && m.separated() &&
           m.separated_for(time) >= settle_time * (1.0 - 1e-12);
  }

  /// Whether to take another step.
  bool go_on(double time, const ImpactMonitor& m, double normal_velocity) const {
    if (settled(time, m, normal_velocity)) return false;
    if (time < end_time * (1.0 - 1e-12)) return true;
    return time < max_end_time * (1.0 - 1e-12) && m.unresolved(normal_velocity);
  }
};

}  // namespace cs::impact
