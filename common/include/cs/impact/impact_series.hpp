// The time series of an impact run (series.h5 / series.csv), one schema for
// both methods: a column a method does not have (SPH: eroded_*, FEM:
// absorbed) is zero.
//
//   time                            [s]
//   particle_com_vx, _vy            the particle's centre-of-mass velocity [m/s]
//   particle_kinetic                its kinetic energy
//   kinetic … external              the EnergyLedger terms (energy_ledger.hpp)
//   total                           EnergyLedger::in_model
//   total_error_rel                 EnergyLedger::error_rel(E0)
//   contact_pairs, dt [s], intact_bonds, broken_bonds, bonded_length [m],
//   bonded_area [m²/m plane strain, m² axisymmetric]                 (ContactState)
//   eroded_points, eroded_mass, eroded_particle_mass             (FEM erosion)
//   remap                           EnergyLedger::remap (FEM remesh)
// Energies are J/m in plane strain and J in axisymmetry, masses kg/m or kg.
#pragma once

#include "cs/deck/case_deck.hpp"
#include "cs/impact/energy_ledger.hpp"
#include "cs/impact/impact_monitor.hpp"
#include "cs/io/time_series.hpp"

#include <array>
#include <cstddef>

namespace cs::impact {

/// Element erosion so far (FEM; zero for SPH).
struct ErosionState {
  std::size_t points = 0;
  double mass = 0.0;
  double particle_mass = 0.0;
};

/// One row of the series.
struct Sample {
  double time = 0.0, dt = 0.0;
  std::array<double, 2> particle_com_velocity{};
  double particle_kinetic = 0.0;
  EnergyLedger energy;
  ContactState contact;
  ErosionState erosion;
};

/// An empty series with the columns and units above.
io::TimeSeries make_impact_series(deck::Geometry geometry);

void append(io::TimeSeries& series, const Sample& s, double e0);

/// Sample cadence in steps: the deck's output.series_every, else about 1000
/// samples over end_time at the first step's Δt.
long long series_interval(int series_every, double end_time, double first_dt);

}  // namespace cs::impact
