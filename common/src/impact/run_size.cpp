// Run-size estimate and limits (see run_size.hpp).
#include "cs/impact/run_size.hpp"

#include "cs/mat/material_library.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace cs::impact {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// A time step at least this fraction of dx / (c_L + v): both solvers' CFL
/// numbers and smoothing lengths give a larger one (sph_options, fem_options).
constexpr double kCourantLowerBound = 0.2;
/// Bytes one point writes per frame (position, velocity, stress, state, in
/// double) and per series row (the impact_series columns).
constexpr double kFrameBytesPerPoint = 64.0;
constexpr double kSeriesRowBytes = 400.0;

double particle_area(const deck::Case& c) {
  const double D = c.particle.diameter;
  return c.particle.shape == deck::ParticleShape::disc ? 0.25 * kPi * D * D : D * c.particle.height;
}

std::string gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes * 1e-9);
  return buf;
}

}  // namespace

RunSize estimate_run_size(const deck::Case& c, const io::RunRequest& req, double bytes_per_point) {
  const int resolution = req.resolution > 0 ? req.resolution : c.simulation.resolution;
  const double velocity = req.velocity > 0.0 ? req.velocity : c.impact.velocity;
  const double dx = c.particle.diameter / resolution;
  RunSize s;
  s.points = (particle_area(c) + c.substrate.width * c.substrate.depth) / (dx * dx);
  const double c_max =
      std::max(deck::case_material(c, c.particle.material).longitudinal_wave_speed(),
               deck::case_material(c, c.substrate.material).longitudinal_wave_speed());
  const double dt = kCourantLowerBound * dx / (c_max + velocity);
  s.steps = c.simulation.max_end_time / dt;
  s.memory_bytes = s.points * bytes_per_point;
  const double series_rows =
      c.output.series_every > 0 ? s.steps / c.output.series_every : std::min(s.steps, 1e5);
  s.output_bytes = (c.output.frames + 1.0) * s.points * kFrameBytesPerPoint +
                   series_rows * kSeriesRowBytes;
  return s;
}

RunLimits machine_limits(const io::RunRequest& req) {
  RunLimits l;
  l.memory_bytes = 0.5 * static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
                   static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (!req.out_dir.empty()) {
    // The run directory may not exist yet: ask the nearest folder that does.
    std::filesystem::path p = std::filesystem::absolute(req.out_dir);
    std::error_code ec;
    while (!std::filesystem::exists(p, ec) && p.has_parent_path() && p != p.parent_path())
      p = p.parent_path();
    const auto space = std::filesystem::space(p, ec);
    if (!ec) l.output_bytes = static_cast<double>(space.available);
  }
  return l;
}

std::string exceeds(const RunSize& size, const RunLimits& limits) {
  char buf[400];
  if (size.memory_bytes > limits.memory_bytes) {
    std::snprintf(buf, sizeof buf,
                  "the run needs about %s of memory for %.3g points, more than the %s "
                  "(half this machine's) a run may take: lower the resolution, or --force",
                  gigabytes(size.memory_bytes).c_str(), size.points,
                  gigabytes(limits.memory_bytes).c_str());
    return buf;
  }
  if (size.point_steps() > limits.point_steps) {
    std::snprintf(buf, sizeof buf,
                  "the run needs about %.3g point-steps (%.3g points x %.3g steps), more than the "
                  "%.3g a run may take: lower the resolution or simulation.max_end_time, or --force",
                  size.point_steps(), size.points, size.steps, limits.point_steps);
    return buf;
  }
  if (limits.output_bytes > 0.0 && size.output_bytes > limits.output_bytes) {
    std::snprintf(buf, sizeof buf,
                  "the run would write about %s, more than the %s free where it writes: lower "
                  "output.frames or the resolution, or --force",
                  gigabytes(size.output_bytes).c_str(), gigabytes(limits.output_bytes).c_str());
    return buf;
  }
  return {};
}

}  // namespace cs::impact
