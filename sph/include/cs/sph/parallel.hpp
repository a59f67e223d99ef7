// When a particle loop is worth an OpenMP team: below a few thousand items the
// fork/join of a parallel region (and, on a loaded machine, a descheduled
// team member) costs more than the loop. Results do not depend on it: every
// loop gathers per particle and reduces only with min/max.
#pragma once

namespace cs::sph {

inline bool worth_parallel(long long items) { return items >= 1024; }

}  // namespace cs::sph
