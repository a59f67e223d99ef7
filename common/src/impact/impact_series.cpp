#include "cs/impact/impact_series.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cs::impact {

namespace {

const std::vector<std::string> kColumns = {
    "time",          "particle_com_vx", "particle_com_vy", "particle_kinetic", "kinetic",
    "internal",      "plastic",         "thermal",         "viscous",          "contact",
    "cohesive",      "absorbed",        "eroded",          "external",         "total",
    "total_error_rel", "contact_pairs", "dt",              "intact_bonds",     "broken_bonds",
    "bonded_length", "bonded_area",     "eroded_points",   "eroded_mass",
    "eroded_particle_mass", "remap"};

}  // namespace

io::TimeSeries make_impact_series(deck::Geometry geometry) {
  io::TimeSeries s(kColumns);
  const bool per_depth = geometry == deck::Geometry::plane_strain;
  const std::string energy = per_depth ? "J/m" : "J", mass = per_depth ? "kg/m" : "kg";
  for (const char* c : {"time", "dt"}) s.set_units(c, "s");
  for (const char* c : {"particle_com_vx", "particle_com_vy"}) s.set_units(c, "m/s");
  for (const char* c : {"particle_kinetic", "kinetic", "internal", "plastic", "thermal", "viscous",
                        "contact", "cohesive", "absorbed", "eroded", "external", "total", "remap"})
    s.set_units(c, energy);
  for (const char* c : {"total_error_rel", "contact_pairs", "intact_bonds", "broken_bonds",
                        "eroded_points"})
    s.set_units(c, "1");
  s.set_units("bonded_length", "m");
  s.set_units("bonded_area", per_depth ? "m^2/m" : "m^2");
  for (const char* c : {"eroded_mass", "eroded_particle_mass"}) s.set_units(c, mass);
  return s;
}

void append(io::TimeSeries& series, const Sample& s, double e0) {
  const EnergyLedger& e = s.energy;
  const ContactState& c = s.contact;
  series.append({s.time, s.particle_com_velocity[0], s.particle_com_velocity[1],
                 s.particle_kinetic, e.kinetic, e.internal, e.plastic, e.thermal, e.viscous,
                 e.contact, e.cohesive, e.absorbed, e.eroded, e.external, e.in_model,
                 e.error_rel(e0), static_cast<double>(c.pairs_in_compression), s.dt,
                 static_cast<double>(c.intact_bonds), static_cast<double>(c.broken_bonds),
                 c.bonded_length, c.bonded_area, static_cast<double>(s.erosion.points), s.erosion.mass,
                 s.erosion.particle_mass, e.remap});
}

long long series_interval(int series_every, double end_time, double first_dt) {
  if (series_every > 0) return series_every;
  if (!(first_dt > 0.0)) return 1;
  return std::max(1LL, std::llround(end_time / first_dt / 1000.0));
}

}  // namespace cs::impact
