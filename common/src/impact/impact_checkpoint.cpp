#include "cs/impact/impact_checkpoint.hpp"

#include "cs/io/checkpoint.hpp"

namespace cs::impact {

CheckpointHeader read_checkpoint_header(const std::filesystem::path& file) {
  io::CheckpointReader ar(file);
  CheckpointHeader h;
  h.checkpoint(ar);
  return h;
}

bool is_checkpoint_of(const CheckpointHeader& h, const io::RunIdentity& id) {
  return h.run.method == id.method && h.run.deck_sha256 == id.deck_sha256 &&
         h.run.velocity_m_s == id.velocity_m_s && h.run.resolution == id.resolution &&
         h.run.cohesion == id.cohesion;
}

}  // namespace cs::impact
