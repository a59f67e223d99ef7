// Field frames of the SPH particles for ParaView and the comparison scripts:
// frames.h5 (a group /frame_NNNNN per frame) and frames.xdmf, written by the
// shared point-cloud writer (cs/io/point_frames.hpp) that the FEM reference's
// nodes use too. Each frame holds the particles as material points
// (cs/impact/material_point_frames.hpp: position, initial_position,
// half_size, temperature, eqps, body, attribute link_length) and the SPH
// fields velocity, deviatoric_stress, pressure, density, damage and bond,
// the particle's cohesive bond state (1 intact, −1 all its bonds broken,
// 0 never bonded; ContactInterface::bond_state).
#pragma once

#include "cs/impact/material_points.hpp"
#include "cs/io/point_frames.hpp"
#include "cs/sph/particle_system.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cs::sph {

class FrameWriter {
public:
  /// dir/frames.h5 and dir/frames.xdmf, created (truncated) at the first frame.
  explicit FrameWriter(const std::filesystem::path& dir) : out_(dir) {}
  /// Run checkpoints: the frame list, and continuing it (io::PointFrameWriter).
  void save(io::CheckpointWriter& ar, const std::string& at) const { out_.save(ar, at); }
  void resume(io::CheckpointReader& ar, const std::string& at) { out_.resume(ar, at); }

  /// Appends a frame of every particle; `points` are the particles' material
  /// points (sph/material_points.hpp), `bond_state` has one value per particle.
  void write(const ParticleData& p, const impact::MaterialPoints& points,
             const std::vector<double>& bond_state, double time);
  int frames() const { return static_cast<int>(out_.frames()); }

private:
  io::PointFrameWriter out_;
};

}  // namespace cs::sph
