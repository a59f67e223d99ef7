#include "cs/sph/frame_writer.hpp"

#include "cs/impact/material_point_frames.hpp"

namespace cs::sph {

void FrameWriter::write(const ParticleData& p, const impact::MaterialPoints& points,
                        const std::vector<double>& bond_state, double time) {
  const std::size_t n = p.size();
  impact::FrameContent frame = impact::frame_content(points);
  std::vector<double> velocity(3 * n, 0.0), deviator(6 * n);
  for (std::size_t i = 0; i < n; ++i) {
    velocity[3 * i] = p.vx[i];
    velocity[3 * i + 1] = p.vy[i];
    // XDMF Tensor6 order: xx, xy, xz, yy, yz, zz.
    const mat::Mat3& s = p.state[i].s;
    const double row[6] = {s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)};
    for (std::size_t k = 0; k < 6; ++k) deviator[6 * i + k] = row[k];
  }
  std::vector<io::PointField>& fields = frame.fields;
  fields.push_back({"velocity", 3, std::move(velocity)});
  fields.push_back({"deviatoric_stress", 6, std::move(deviator)});
  const auto scalar = [&](const char* name, auto get) {
    io::PointField f{name, 1, std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) f.values[i] = get(i);
    fields.push_back(std::move(f));
  };
  scalar("pressure", [&](std::size_t i) { return p.state[i].p; });
  scalar("density", [&](std::size_t i) { return p.rho[i]; });
  scalar("damage", [&](std::size_t i) { return p.state[i].damage; });
  // Where the artificial viscosity and stress heated the material: each
  // particle's share of the ledger's viscous term (cumulative, its sum).
  scalar("viscous_work", [&](std::size_t i) { return p.viscous_work[i]; });
  fields.push_back({"bond", 1, bond_state});
  out_.write(time, frame.position, fields, frame.attributes);
}

}  // namespace cs::sph
