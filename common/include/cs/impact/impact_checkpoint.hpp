// Run checkpoints of an impact (docs/design.md, "Checkpoints and restart").
//
// With a checkpoint interval, run_impact writes DIR/checkpoint.h5 after the
// first step at or past each multiple of the interval: this header (which
// run it is and where it stood), the time loop's own state (monitor, frame
// schedule, series interval, E0), the series so far, and the solver's whole
// state through its probe (ImpactProbe::save). A run started with
// `resume_from` rebuilds its solver from the deck, restores all of that and
// continues the loop where the checkpoint left it: the result is bitwise that
// of the uninterrupted run, for the same binary and thread count. The file
// goes when the run ends well, before its summary.json is written; a failed
// run keeps it in DIR.partial (and its failed record in DIR), to be continued.
#pragma once

#include "cs/io/result_record.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cs::impact {

inline constexpr const char* kCheckpointFile = "checkpoint.h5";

/// Which run a checkpoint belongs to, and where it stood.
struct CheckpointHeader {
  io::RunIdentity run;                 ///< method, deck hash, speed, resolution, cohesion
  std::filesystem::path deck_file;     ///< the deck as the run was given it
  std::vector<std::string> overrides;  ///< its --set assignments
  int threads = 0;                     ///< the OpenMP threads of the run
  bool force = false;                  ///< run with --force
  double every = 0.0;                  ///< checkpoint interval [s]
  std::string commit;                  ///< the csbench that wrote it
  double time = 0.0;                   ///< simulated time at the checkpoint [s]
  long long steps = 0;                 ///< steps at the checkpoint

  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("run.method", run.method), ar("run.deck_sha256", run.deck_sha256);
    ar("run.velocity", run.velocity_m_s), ar("run.resolution", run.resolution);
    ar("run.cohesion", run.cohesion);
    std::string deck = deck_file.string(), sets;
    for (const std::string& o : overrides) sets += o + '\n';
    ar("run.deck_file", deck), ar("run.overrides", sets);
    if constexpr (!Archive::saving) {
      deck_file = deck;
      overrides.clear();
      for (std::size_t a = 0, b; (b = sets.find('\n', a)) != std::string::npos; a = b + 1)
        overrides.push_back(sets.substr(a, b - a));
    }
    ar("run.threads", threads), ar("run.force", force), ar("run.checkpoint_every", every);
    ar("run.commit", commit), ar("run.time", time), ar("run.steps", steps);
  }
};

/// The checkpoint's header (throws std::runtime_error naming the file).
CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);

}  // namespace cs::impact
