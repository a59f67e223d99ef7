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

/// Everything `run_method` would refuse before the solver starts, thrown as
/// one located line: a method not built, the method's own deck refusals
/// (its section, a geometry or shape it cannot run), an impact beyond the
/// EOS fits, a run-size estimate beyond this machine's limits (unless
/// req.force). `csbench check` and `sweep` call it before running anything.
void check_runnable(const std::string& method, const deck::Case& c, const io::RunRequest& req);

/// The research options the deck sets for `method` (dotted keys under
/// [<method>.experimental]), which `csbench check` warns of.
std::vector<std::string> research_options(const std::string& method, const deck::Case& c);

/// Runs one impact with `method`. Never throws: a refusal (check_runnable),
/// an exception from the solver (bad parameter, I/O error) or a directory
/// another csbench is writing comes back as a record with status
/// "failed: <what>", so sweeps go on. With req.out_dir set, the run goes to
/// DIR.partial and replaces DIR atomically at the end; a failed run never
/// replaces a complete one (its files go to DIR.failed).
io::ResultRecord run_method(const std::string& method, const deck::Case& c,
                            const io::RunRequest& req);

/// <method>_v<V>_r<N>_coh-<on|off>: the run directory name of one combination.
std::string run_name(const std::string& method, double velocity, int resolution, bool cohesion);

}  // namespace cs::bench
