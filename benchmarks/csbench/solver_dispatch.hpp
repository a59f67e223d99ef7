// The one place csbench picks a solver by name.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"

#include <string>
#include <vector>

namespace cs::bench {

/// Methods built into this csbench ("sph", "fem").
std::vector<std::string> available_methods();

/// Runs one impact with `method`. Never throws for a failure inside the run:
/// an exception from the solver (bad parameter, I/O error) comes back as a
/// record with status "failed: <what>", so sweeps go on.
io::ResultRecord run_method(const std::string& method, const deck::Case& c,
                            const io::RunRequest& req);

/// Validates the deck's solver sections ([sph], [fem]) of the built methods;
/// throws DeckError naming file, line and key.
void validate_solver_sections(const deck::Case& c);

/// <method>_v<V>_r<N>_coh-<on|off>: the run directory name of one combination.
std::string run_name(const std::string& method, double velocity, int resolution, bool cohesion);

}  // namespace cs::bench
