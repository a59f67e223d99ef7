// What a solver offers the impact driver (impact_run.hpp): one step at a time,
// and read-outs of its state. SPH and FEM each implement this in a few lines
// over their own solver; everything that decides and measures the outcome
// stays on this side.
#pragma once

#include "cs/impact/impact_series.hpp"
#include "cs/impact/material_points.hpp"
#include "cs/io/checkpoint.hpp"

#include <array>
#include <string>

namespace cs::impact {

class ImpactProbe {
public:
  virtual ~ImpactProbe() = default;

  /// One explicit step; false once the run has failed (failure() says why).
  virtual bool advance() = 0;
  virtual std::string failure() const = 0;

  virtual double time() const = 0;
  virtual double time_step() const = 0;  ///< Δt of the next step [s]
  virtual long long steps() const = 0;

  /// Centre-of-mass velocity of the particle body [m/s]; [1] is normal to the
  /// substrate, positive away from it.
  virtual std::array<double, 2> particle_com_velocity() const = 0;
  virtual double particle_kinetic_energy() const = 0;
  virtual ContactState contact() const = 0;
  virtual EnergyLedger energy() const = 0;
  virtual ErosionState erosion() const { return {}; }

  /// The material points now (see material_points.hpp).
  virtual MaterialPoints material_points() const = 0;
  /// Appends the state now to the run's frames.
  virtual void write_frame() = 0;

  /// Run checkpoints (cs/io/checkpoint.hpp): save() writes the solver's whole
  /// state and that of its frame writers; restore(), on a probe built from the
  /// same deck, reads it back, drops the frames written after the checkpoint
  /// and continues the frame files from there.
  virtual void save(io::CheckpointWriter& ar) = 0;
  virtual void restore(io::CheckpointReader& ar) = 0;
};

}  // namespace cs::impact
