// The time loop of an impact and the result record it ends with, the same for
// both methods (docs/design.md, "The impact-outcome layer"):
//
//   sample → step → observe contact → sample every k steps → frames when due
//   → progress → stop by the end rule; then the outcome, the metrics from the
//   material points and the energy ledger go into the record.
//
// The caller (sph::run, fem::run) builds its solver, wraps it in an
// ImpactProbe, fills the record's identity (method, case, velocity,
// resolution, cohesion, provenance, n_points), calls run_impact and writes
// the outputs with write_impact_outputs.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/end_rule.hpp"
#include "cs/impact/impact_checkpoint.hpp"
#include "cs/impact/impact_probe.hpp"
#include "cs/io/result_record.hpp"
#include "cs/io/run_request.hpp"
#include "cs/io/time_series.hpp"

#include <filesystem>
#include <string>

namespace cs::impact {

struct RunSetup {
  EndRule end;
  int frames = 0;        ///< deck output.frames; 0 when nothing is written
  int series_every = 0;  ///< deck output.series_every
  int particle_body = 0, substrate_body = 1;
  double diameter = 0.0;
  deck::Geometry geometry = deck::Geometry::plane_strain;
  bool progress = true;
  std::string method;    ///< prefix of the progress lines
  /// Checkpoints (impact_checkpoint.hpp): none while `every` is 0.
  struct Checkpoints {
    double every = 0.0;                 ///< [s] of simulated time
    std::filesystem::path file;         ///< DIR/checkpoint.h5
    std::filesystem::path resume_from;  ///< continue from this checkpoint
    CheckpointHeader header;            ///< the run's identity, written into each
  } checkpoints;
};

/// The run's impact speed and resolution: the request's where it gives one
/// (> 0), else the deck's. The one rule every caller applies.
double run_velocity(const deck::Case& c, const io::RunRequest& request);
int run_resolution(const deck::Case& c, const io::RunRequest& request);

/// Method, deck hash, velocity and resolution (run_velocity, run_resolution)
/// and cohesion: what a record or a checkpoint of this run carries.
io::RunIdentity run_identity(const std::string& method, const deck::Case& c,
                             const io::RunRequest& request);

/// A record with the run's identity: method, case, velocity and resolution
/// (the request's, else the deck's), cohesion, provenance (threads as OpenMP
/// has them now).
io::ResultRecord start_record(const std::string& method, const deck::Case& c,
                              const io::RunRequest& request);

/// The loop's settings from the deck and the request (no frames without an
/// output directory; bodies 0 = particle, 1 = substrate; D from the deck).
RunSetup run_setup(const std::string& method, const deck::Case& c, const io::RunRequest& request);

/// Runs the impact to its end and fills rec's outcome, metrics, energies,
/// step count and speed; `series` receives the histories.
void run_impact(ImpactProbe& probe, const RunSetup& setup, io::ResultRecord& rec,
                io::TimeSeries& series);

/// series.h5, series.csv and, last, summary.json (which marks a finished run)
/// into dir; a failure to write turns an ok record into a failed one, and
/// the summary is written with write_summary_making_room.
/// Writes rec's summary.json into dir. When the disk refuses it (full), the
/// run's bulk (frames.h5, frames.xdmf, series.h5, series.csv) is removed,
/// the record marked failed with the reason if it was ok, and the small
/// summary written again: a run on a full disk still leaves its record.
/// Throws only if even that fails.
void write_summary_making_room(io::ResultRecord& rec, const std::filesystem::path& dir);

void write_impact_outputs(io::ResultRecord& rec, const io::TimeSeries& series,
                          const std::filesystem::path& dir);

}  // namespace cs::impact
