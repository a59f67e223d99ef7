// Entry point of the FEM reference solver for the harness (csbench run/sweep).
// No deal.II include here: the command-line front end includes this header.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/run_size.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"

namespace cs::fem {

/// Runs one impact of `c` as asked by `request` with the explicit
/// updated-Lagrangian FEM and returns its result record (method "fem").
/// Deck errors throw deck::DeckError; numerical trouble (element inversion
/// beyond repair, time-step collapse, NaN) never throws: the record then has
/// status "failed: <diagnosis>" and the metrics up to that point. When
/// request.out_dir is set, writes series.h5/series.csv, frames and, last,
/// summary.json (atomically).
io::ResultRecord run(const deck::Case& c, const io::RunRequest& request);

/// Throws the located deck::DeckError for the first thing in `c` the FEM
/// reference refuses before it starts (the [fem] section, a particle shape or
/// substrate it cannot mesh), so that `csbench check` says what `run` would.
/// Returns how its time step and memory scale with the lattice, for the
/// run-size estimate.
impact::StepModel check_deck(const deck::Case& c);

}  // namespace cs::fem
