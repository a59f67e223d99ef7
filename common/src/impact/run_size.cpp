// Run-size estimate and limits (see run_size.hpp).
#include "cs/impact/run_size.hpp"

#include "cs/impact/impact_run.hpp"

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
/// The diffusion limit's factor on dx² / α (run_size.hpp, StepModel).
constexpr double kDiffusionStepFactor = 0.1;
/// Bytes one point writes per frame (position, velocity, stress, state, in
/// double) and per series row (the impact_series columns).
constexpr double kFrameBytesPerPoint = 64.0;
constexpr double kSeriesRowBytes = 400.0;

/// Lattice points of a w × d rectangle at spacing dx: at least one row and
/// one column, as the lattice builders make them.
double lattice_points(double w, double d, double dx) {
  return std::max(1.0, std::ceil(w / dx)) * std::max(1.0, std::ceil(d / dx));
}

double particle_points(const deck::Case& c, double dx) {
  const double D = c.particle.diameter;
  if (c.particle.shape == deck::ParticleShape::disc)
    return std::max(1.0, std::ceil(0.25 * kPi * D * D / (dx * dx)));
  return lattice_points(D, c.particle.height, dx);
}

/// α = k / (ρ c_p) of a material, 0 when the run does not conduct heat.
double diffusivity(const deck::Case& c, const std::string& material) {
  if (!c.simulation.heat_conduction) return 0.0;
  const mat::MaterialParams m = deck::case_material(c, material);
  return m.thermal_conductivity / (m.rho0 * m.specific_heat);
}

std::string gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes * 1e-9);
  return buf;
}

}  // namespace

RunSize estimate_run_size(const deck::Case& c, const io::RunRequest& req, const StepModel& model) {
  const int resolution = run_resolution(c, req);
  const double velocity = run_velocity(c, req);
  const double dx = c.particle.diameter / resolution;
  RunSize s;
  s.points = particle_points(c, dx) + lattice_points(c.substrate.width, c.substrate.depth, dx);
  const double c_max =
      std::max(deck::case_material(c, c.particle.material).longitudinal_wave_speed(),
               deck::case_material(c, c.substrate.material).longitudinal_wave_speed());
  double dt = model.fixed_time_step > 0.0 ? model.fixed_time_step
                                          : model.courant * dx / (c_max + velocity);
  const double alpha = std::max(diffusivity(c, c.particle.material), diffusivity(c, c.substrate.material));
  if (alpha > 0.0) dt = std::min(dt, kDiffusionStepFactor * dx * dx / alpha);
  s.steps = std::ceil(c.simulation.max_end_time / dt);
  s.step_key = model.step_key;
  s.memory_bytes = s.points * model.bytes_per_point;
  const double series_rows =
      c.output.series_every > 0 ? s.steps / c.output.series_every : std::min(s.steps, 1e5);
  s.output_bytes = (c.output.frames + 1.0) * s.points * kFrameBytesPerPoint +
                   series_rows * kSeriesRowBytes;
  return s;
}

Refusal unresolvable_body(const deck::Case& c, const io::RunRequest& req) {
  const int resolution = run_resolution(c, req);
  const double dx = c.particle.diameter / resolution;
  auto too_thin = [&](const char* key, double size) -> Refusal {
    if (size >= 2.0 * dx) return {};
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%.4g m is thinner than two lattice spacings (2 D / resolution = %.4g m at "
                  "resolution %d): the body cannot be represented",
                  size, 2.0 * dx, resolution);
    return {key, buf};
  };
  if (c.particle.shape == deck::ParticleShape::rectangle)
    if (Refusal u = too_thin("particle.height", c.particle.height); !u.empty()) return u;
  if (Refusal u = too_thin("substrate.depth", c.substrate.depth); !u.empty()) return u;
  return {};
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

Refusal exceeds(const RunSize& size, const RunLimits& limits) {
  char buf[400];
  if (size.memory_bytes > limits.memory_bytes) {
    std::snprintf(buf, sizeof buf,
                  "the run needs about %s of memory for %.3g points, more than the %s "
                  "(half this machine's) a run may take: lower the resolution, or --force",
                  gigabytes(size.memory_bytes).c_str(), size.points,
                  gigabytes(limits.memory_bytes).c_str());
    return {"simulation.resolution", buf};
  }
  if (size.point_steps() > limits.point_steps) {
    std::snprintf(buf, sizeof buf,
                  "the run needs about %.3g point-steps (%.3g points x %.3g steps), more than the "
                  "%.3g a run may take: %s the resolution or simulation.max_end_time, or --force",
                  size.point_steps(), size.points, size.steps, limits.point_steps,
                  size.step_key.empty() ? "lower" : "give a larger time step, lower");
    return {size.step_key.empty() ? "simulation.resolution" : size.step_key, buf};
  }
  if (limits.output_bytes >= 0.0 && size.output_bytes > limits.output_bytes) {
    std::snprintf(buf, sizeof buf,
                  "the run would write about %s, more than the %s free where it writes: lower "
                  "output.frames or the resolution, or --force",
                  gigabytes(size.output_bytes).c_str(), gigabytes(limits.output_bytes).c_str());
    return {"output.frames", buf};
  }
  return {};
}

}  // namespace cs::impact
