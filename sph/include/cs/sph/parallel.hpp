// How the SPH particle loops are split between threads. Results do not depend
// on it: every loop gathers per particle and reduces only with min/max or
// integer sums, so any split gives the same bits. The pair passes and the
// drift take a cs::parallel::BalancedSplit (common/include/cs/parallel/
// balanced_split.hpp: contiguous parts cut by cost and the threads' measured
// rates); Solver::rebalance estimates the costs.
#pragma once

#include "cs/parallel/balanced_split.hpp"

namespace cs::sph {

// Below a few thousand items the fork/join of a parallel region (and, on a
// loaded machine, a descheduled team member) costs more than the loop.
inline bool worth_parallel(long long items) { return items >= 1024; }

using parallel::BalancedSplit;

}  // namespace cs::sph
