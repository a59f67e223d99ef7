#include "cs/impact/material_point_frames.hpp"

#include <stdexcept>

namespace cs::impact {

FrameContent frame_content(const MaterialPoints& p) {
  const std::size_t n = p.size();
  FrameContent c;
  c.position.assign(3 * n, 0.0);
  io::PointField initial{"initial_position", 3, std::vector<double>(3 * n, 0.0), true};
  for (std::size_t i = 0; i < n; ++i) {
    c.position[3 * i] = p.x[i], c.position[3 * i + 1] = p.y[i];
    initial.values[3 * i] = p.x0[i], initial.values[3 * i + 1] = p.y0[i];
  }
  c.fields.push_back(std::move(initial));
  c.fields.push_back({"half_size", 1, p.half_size, true});
  c.fields.push_back({"temperature", 1, p.temperature, true});
  c.fields.push_back({"eqps", 1, p.eqps, true});
  io::PointField body{"body", 1, std::vector<double>(n), false};
  for (std::size_t i = 0; i < n; ++i) body.values[i] = p.body[i];
  c.fields.push_back(std::move(body));
  c.attributes.emplace_back("link_length", p.link_length);
  return c;
}

MaterialPoints material_points_of(const io::PointFrame& f) {
  const auto field = [&](const char* name, std::size_t components) -> const std::vector<double>& {
    const auto it = f.fields.find(name);
    if (it == f.fields.end() || it->second.size() != components * f.n)
      throw std::runtime_error(std::string("frame without the material-point field ") + name);
    return it->second;
  };
  MaterialPoints p;
  p.resize(f.n);
  const auto& x0 = field("initial_position", 3);
  const auto& body = field("body", 1);
  for (std::size_t i = 0; i < f.n; ++i) {
    p.x[i] = f.position[3 * i], p.y[i] = f.position[3 * i + 1];
    p.x0[i] = x0[3 * i], p.y0[i] = x0[3 * i + 1];
    p.body[i] = static_cast<int>(body[i]);
  }
  p.half_size = field("half_size", 1);
  p.temperature = field("temperature", 1);
  p.eqps = field("eqps", 1);
  const auto link = f.attributes.find("link_length");
  if (link == f.attributes.end()) throw std::runtime_error("frame without link_length");
  p.link_length = link->second;
  return p;
}

}  // namespace cs::impact
