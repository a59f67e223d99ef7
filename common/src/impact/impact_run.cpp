#include "cs/impact/impact_run.hpp"

#include "cs/impact/frame_schedule.hpp"
#include "cs/impact/impact_metrics.hpp"
#include "cs/impact/impact_outcome.hpp"
#include "cs/impact/progress_display.hpp"
#include "cs/impact/run_validity.hpp"
#include "cs/io/text_output.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <string>

namespace cs::impact {

namespace {

using Clock = std::chrono::steady_clock;

Sample sample_of(const ImpactProbe& p) {
  Sample s;
  s.time = p.time();
  s.dt = p.time_step();
  s.particle_com_velocity = p.particle_com_velocity();
  s.particle_kinetic = p.particle_kinetic_energy();
  s.energy = p.energy();
  s.contact = p.contact();
  s.erosion = p.erosion();
  return s;
}

std::string um(double x) { return io::format("%f um", x * 1e6); }

/// Where a blow-up shows in the material: the hottest and the coldest
/// material point, with their body and position.
std::string temperature_extremes(const MaterialPoints& mp, int particle_body) {
  if (mp.temperature.empty()) return "";
  std::size_t hot = 0, cold = 0;
  for (std::size_t i = 1; i < mp.temperature.size(); ++i) {
    if (mp.temperature[i] > mp.temperature[hot]) hot = i;
    if (mp.temperature[i] < mp.temperature[cold]) cold = i;
  }
  const auto at = [&](std::size_t i) {
    char s[160];
    std::snprintf(s, sizeof s, "T = %.0f K at point %zu of the %s, (%.2f, %.2f) um", mp.temperature[i], i,
                  mp.body[i] == particle_body ? "particle" : "substrate", mp.x[i] * 1e6, mp.y[i] * 1e6);
    return std::string(s);
  };
  return "; hottest " + at(hot) + ", coldest " + at(cold);
}

}  // namespace

double run_velocity(const deck::Case& c, const io::RunRequest& request) {
  return request.velocity > 0.0 ? request.velocity : c.impact.velocity;
}

int run_resolution(const deck::Case& c, const io::RunRequest& request) {
  return request.resolution > 0 ? request.resolution : c.simulation.resolution;
}

io::RunIdentity run_identity(const std::string& method, const deck::Case& c,
                             const io::RunRequest& request) {
  return {method, c.sha256, run_velocity(c, request), run_resolution(c, request), request.cohesion};
}

io::ResultRecord start_record(const std::string& method, const deck::Case& c,
                              const io::RunRequest& request) {
  const io::RunIdentity id = run_identity(method, c, request);
  io::ResultRecord rec;
  rec.method = method;
  rec.case_name = c.name;
  rec.velocity_m_s = id.velocity_m_s;
  rec.resolution = id.resolution;
  rec.cohesion = id.cohesion;
  rec.provenance = io::current_provenance(c.sha256);
  rec.provenance.threads = omp_get_max_threads();
  rec.provenance.materials = {deck::particle_material(c)};
  if (c.substrate.material != c.particle.material)
    rec.provenance.materials.push_back(deck::substrate_material(c));
  return rec;
}

RunSetup run_setup(const std::string& method, const deck::Case& c, const io::RunRequest& request) {
  RunSetup s;
  s.end = EndRule::from(c.simulation);
  s.frames = request.out_dir.empty() ? 0 : c.output.frames;
  s.series_every = c.output.series_every;
  s.diameter = c.particle.diameter;
  s.geometry = c.geometry;
  s.progress = request.progress;
  s.method = method;
  if (request.checkpoint_every > 0.0 && !request.out_dir.empty()) {
    s.checkpoints.every = request.checkpoint_every;
    s.checkpoints.file = request.out_dir / kCheckpointFile;
    CheckpointHeader& h = s.checkpoints.header;
    h.run = run_identity(method, c, request);
    h.deck_file = std::filesystem::absolute(c.file);  // --restart from any directory
    h.overrides = c.overrides;
    h.threads = omp_get_max_threads();
    h.force = request.force;
    h.every = request.checkpoint_every;
    h.commit = io::current_provenance(c.sha256).git_commit;
  }
  s.checkpoints.resume_from = request.resume_from;
  return s;
}

namespace {

/// The time loop's own state: with the probe's and the series, what a
/// checkpoint holds (impact_checkpoint.hpp).
struct LoopState {
  ImpactMonitor monitor;
  FrameSchedule frames;
  long long every = 1;          ///< series sample interval [steps]
  double e0 = 0.0;              ///< energy in the model at t = 0
  double vn = 0.0;              ///< normal centre-of-mass velocity of the particle
  double stepping_s = 0.0;      ///< wall time spent in steps (not part of the result)
  double next_checkpoint = 0.0; ///< simulated time of the next checkpoint
  /// x0 of the substrate's undeformed-top points at t = 0: which of them
  /// eroded, at the end (run_validity.hpp).
  std::vector<double> initial_top;

  template <class Archive>
  void checkpoint(Archive& ar) {
    monitor.checkpoint(ar, "loop.monitor.");
    frames.checkpoint(ar, "loop.frames.");
    ar("loop.every", every), ar("loop.e0", e0), ar("loop.vn", vn);
    ar("loop.stepping_s", stepping_s), ar("loop.next_checkpoint", next_checkpoint);
    ar("loop.initial_top", initial_top);
  }
};

/// This side's part of a checkpoint, the same list for saving and restoring;
/// the solver's part is the probe's (save, restore).
template <class Archive>
void checkpoint_loop(Archive& ar, CheckpointHeader& header, LoopState& loop, io::TimeSeries& series) {
  header.checkpoint(ar);
  loop.checkpoint(ar);
  series.checkpoint(ar, "series.");
}

void save_checkpoint(const RunSetup& setup, LoopState& loop, io::TimeSeries& series,
                     ImpactProbe& probe) {
  CheckpointHeader header = setup.checkpoints.header;
  header.time = probe.time();
  header.steps = probe.steps();
  io::CheckpointWriter ar(setup.checkpoints.file);
  checkpoint_loop(ar, header, loop, series);
  probe.save(ar);
  ar.commit();
}

void restore_checkpoint(const RunSetup& setup, LoopState& loop, io::TimeSeries& series,
                        ImpactProbe& probe) {
  io::CheckpointReader ar(setup.checkpoints.resume_from);
  CheckpointHeader header;
  // Into copies: a refused checkpoint leaves the loop and the series that a
  // failed run then writes as they were.
  LoopState restored_loop = loop;
  io::TimeSeries restored_series = series;
  checkpoint_loop(ar, header, restored_loop, restored_series);
  probe.restore(ar);
  if (probe.steps() != header.steps)
    ar.fail("run.steps", "disagrees with the solver's step count");
  if (restored_loop.every < 1) ar.fail("loop.every", "must be at least one step");
  loop = std::move(restored_loop);
  series = std::move(restored_series);
  std::fprintf(stderr, "%s: resuming from %s at %.3f ns (step %lld)\n", setup.method.c_str(),
               setup.checkpoints.resume_from.string().c_str(), header.time * 1e9, header.steps);
}

/// After a step: a checkpoint when its time has come. A checkpoint that cannot
/// be written (a full disk) costs the run its restart point, not its result.
void checkpoint_if_due(const RunSetup& setup, LoopState& loop, io::TimeSeries& series,
                       ImpactProbe& probe) {
  const double every = setup.checkpoints.every;
  if (!(every > 0.0) || probe.time() < loop.next_checkpoint) return;
  // The first multiple of the interval past now, in one step (an interval
  // of 1e-300 s must not count its way there).
  loop.next_checkpoint = (std::floor(probe.time() / every) + 1.0) * every;
  try {
    const auto t0 = Clock::now();
    save_checkpoint(setup, loop, series, probe);
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(setup.checkpoints.file, ec);
    std::fprintf(stderr, "%s: checkpoint at %.3f ns, step %lld (%.1f MB in %.2f s)\n",
                 setup.method.c_str(), probe.time() * 1e9, probe.steps(),
                 ec ? 0.0 : static_cast<double>(bytes) / 1e6,
                 std::chrono::duration<double>(Clock::now() - t0).count());
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "%s: no checkpoint at %.3f ns: %s\n", setup.method.c_str(),
                 probe.time() * 1e9, ex.what());
  }
}

}  // namespace

void run_impact(ImpactProbe& probe, const RunSetup& setup, io::ResultRecord& rec,
                io::TimeSeries& series) {
  const EndRule& rule = setup.end;
  ProgressDisplay progress(setup.method, setup.progress, rule.end_time);
  LoopState loop{ImpactMonitor{}, FrameSchedule(setup.frames, rule.end_time), 1, 0.0, 0.0, 0.0, 0.0, {}};
  if (!setup.checkpoints.resume_from.empty()) {
    restore_checkpoint(setup, loop, series, probe);
  } else {
    loop.every = series_interval(setup.series_every, rule.end_time, probe.time_step());
    loop.e0 = probe.energy().in_model;
    loop.vn = probe.particle_com_velocity()[1];
    loop.next_checkpoint = setup.checkpoints.every;
    loop.initial_top = top_initial_positions(probe.material_points(), setup.substrate_body, setup.diameter);
    append(series, sample_of(probe), loop.e0);
    if (loop.frames.due(probe.time())) probe.write_frame();
  }
  const long long every = loop.every;
  const double e0 = loop.e0;
  ImpactMonitor& monitor = loop.monitor;
  FrameSchedule& frames = loop.frames;

  bool failed = false;
  std::string blow_up;  // the energy budget's diagnosis, when it breaks
  EnergyLedger last_energy = probe.energy();
  while (rule.go_on(probe.time(), monitor, loop.vn)) {
    const auto t0 = Clock::now();
    const bool ok = probe.advance();
    loop.stepping_s += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!ok) {
      failed = true;
      break;
    }
    monitor.observe(probe.time(), probe.contact());
    loop.vn = probe.particle_com_velocity()[1];
    monitor.note_motion(loop.vn);
    if (probe.steps() % every == 0) {
      const Sample s = sample_of(probe);
      append(series, s, e0);
      blow_up = energy_blow_up(s.energy, last_energy, e0);
      last_energy = s.energy;
      if (!blow_up.empty()) {
        char at[96];
        std::snprintf(at, sizeof at, " at t = %.3f ns (step %lld)", probe.time() * 1e9, probe.steps());
        blow_up += at + temperature_extremes(probe.material_points(), setup.particle_body);
        failed = true;
        break;
      }
    }
    if (frames.due(probe.time())) probe.write_frame();
    progress.update(probe.steps(), probe.time(), probe.time_step());
    checkpoint_if_due(setup, loop, series, probe);
  }
  progress.finish(probe.steps(), probe.time());
  if (probe.steps() % every != 0 || (failed && blow_up.empty())) append(series, sample_of(probe), e0);
  if (frames.final_due(probe.time(), failed)) probe.write_frame();
  const double vn = loop.vn, stepping_s = loop.stepping_s;

  rec.n_steps = probe.steps();
  rec.point_steps_per_s = stepping_s > 0.0 ? static_cast<double>(rec.n_points) *
                                                 static_cast<double>(rec.n_steps) / stepping_s
                                           : 0.0;
  rec.energy = probe.energy().record(e0);

  const MaterialPoints end_points = probe.material_points();
  const ImpactMetrics m = measure_impact(end_points, setup.particle_body,
                                         setup.substrate_body, setup.diameter, setup.geometry);
  rec.flattening_ratio = m.flattening_ratio;
  rec.foot_radius_m = m.foot_radius;
  rec.final_length_m = m.final_length;
  rec.crater_depth_m = m.crater_depth;
  rec.penetration_depth_m = m.penetration_depth;
  rec.max_temperature_K = m.max_temperature;
  rec.max_eqps = m.max_eqps;
  rec.contact_time_s = monitor.contact_time();

  const Outcome o = decide_outcome(monitor, vn, rec.velocity_m_s, rule.end_time);
  rec.bonded = o.bonded;
  rec.cor = o.cor;
  rec.rebound_velocity_m_s = o.rebound_velocity;
  const ValidityInputs validity{setup.particle_body, setup.substrate_body, setup.diameter,
                                setup.diameter / rec.resolution, setup.geometry, e0, o.cor,
                                rec.energy.total_error_rel, m.foot_radius};
  rec.validity = assess_validity(end_points, validity, loop.initial_top);
  rec.status = o.status;
  if (failed)
    rec.status = "failed: " + (blow_up.empty() ? probe.failure() : blow_up);
  else if (rec.ok() && m.penetration_depth > m.crater_depth + setup.diameter)
    // The splat's bottom lies a diameter below the deepest crater point: it
    // went through the substrate surface instead of pressing into it.
    rec.status = "failed: the particle passed through the substrate surface (contact "
                 "tunnelling: particle bottom " + um(m.penetration_depth) + " deep, crater " +
                 um(m.crater_depth) + ")";
}

void write_impact_outputs(io::ResultRecord& rec, const io::TimeSeries& series,
                          const std::filesystem::path& dir) {
  try {
    std::filesystem::create_directories(dir);
    // A finished run has nothing to resume; a failed one keeps its last
    // checkpoint, so that --restart continues it once the cause is mended
    // (a deleted frames file, a full disk).
    if (rec.ok()) std::filesystem::remove(dir / kCheckpointFile);
    series.write_hdf5(dir / "series.h5");
    series.write_csv(dir / "series.csv");
  } catch (const std::exception& ex) {
    if (rec.ok()) rec.status = std::string("failed: writing outputs: ") + ex.what();
  }
  write_summary_making_room(rec, dir);  // last: marks a finished run
}

void write_summary_making_room(io::ResultRecord& rec, const std::filesystem::path& dir) {
  try {
    io::write_run_summary(rec, dir);
  } catch (const std::exception& ex) {
    std::error_code ignored;
    for (const char* bulk : {"frames.h5", "frames.xdmf", "frames.xdmf.tmp", "series.h5", "series.csv"})
      std::filesystem::remove(dir / bulk, ignored);
    if (rec.ok()) rec.status = std::string("failed: ") + ex.what();
    io::write_run_summary(rec, dir);
  }
}

}  // namespace cs::impact
