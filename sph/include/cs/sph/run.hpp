// One SPH impact run of a case deck: what `csbench run CASE --method sph` calls.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/run_size.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"

namespace cs::sph {

/// Runs the impact of `c` as `req` asks and returns its record. Never throws
/// for numerical trouble or bad input: a blow-up (NaN/Inf, time-step collapse,
/// a particle leaving the domain) or an unusable deck gives status
/// "failed: <diagnosis>". With req.out_dir set it writes there series.h5 and
/// series.csv (particle centre-of-mass velocity, kinetic energy, energy
/// budget), frames.h5 + frames.xdmf and, last, summary.json — a failed run
/// never replaces a complete (status ok) summary.json; it writes
/// summary_failed.json beside it instead.
io::ResultRecord run(const deck::Case& c, const io::RunRequest& req);

/// Throws the located deck::DeckError for the first thing in `c` the SPH
/// solver refuses before it starts (the [sph] section, the geometry), so that
/// `csbench check` says what `run` would. Returns how its time step and
/// memory scale with the lattice, for the run-size estimate.
impact::StepModel check_deck(const deck::Case& c);

}  // namespace cs::sph
