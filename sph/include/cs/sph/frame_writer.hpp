// Field frames for ParaView: one HDF5 file (frames.h5, a group /frame_NNNNN
// per frame with datasets position, velocity, pressure, deviatoric_stress,
// density, eqps, temperature, damage, body — positions in double, fields in
// single precision — and attribute time) and an XDMF 3
// file (frames.xdmf: a temporal collection of Polyvertex grids pointing into
// frames.h5). The XDMF is rewritten after every frame, so a run that stops
// early still leaves a readable set.
#pragma once

#include "cs/sph/particle_system.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cs::sph {

class FrameWriter {
public:
  /// Creates (truncates) dir/frames.h5 and dir/frames.xdmf.
  explicit FrameWriter(const std::filesystem::path& dir);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void write(const ParticleData& p, double time);
  int frames() const { return static_cast<int>(times_.size()); }

private:
  void write_xdmf() const;

  std::filesystem::path dir_;
  long long file_ = -1;  // hid_t
  std::vector<double> times_;
  std::vector<std::size_t> sizes_;
};

}  // namespace cs::sph
