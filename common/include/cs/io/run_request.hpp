// What the harness asks a solver to run: one impact of one case deck. Each
// solver exposes `io::ResultRecord run(const deck::Case&, const io::RunRequest&)`
// in its own namespace (cs::sph::run, cs::fem::run).
#pragma once

#include <filesystem>

namespace cs::io {

struct RunRequest {
  double velocity = 0.0;           ///< impact speed [m/s] (deck value unless overridden)
  int resolution = 0;              ///< points across the particle diameter
  bool cohesion = false;           ///< Dugdale–Barenblatt bonding on/off
  std::filesystem::path out_dir;   ///< run directory (summary.json, series.h5, frames.h5/.xdmf); empty = write nothing
  bool progress = true;            ///< progress display (terminal) or log lines
  int threads = 0;                 ///< OpenMP threads; 0 = the OpenMP default
  bool force = false;              ///< run even beyond the size limits (cs/impact/run_size.hpp)
  double checkpoint_every = 0.0;   ///< [s] of simulated time between checkpoints; 0 = none
  std::filesystem::path resume_from;  ///< a checkpoint of this run to continue from (impact_checkpoint.hpp)
};

}  // namespace cs::io
