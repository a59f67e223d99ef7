#include "cs/impact/impact_checkpoint.hpp"

#include "cs/io/checkpoint.hpp"

namespace cs::impact {

CheckpointHeader read_checkpoint_header(const std::filesystem::path& file) {
  io::CheckpointReader ar(file);
  CheckpointHeader h;
  h.checkpoint(ar);
  return h;
}

}  // namespace cs::impact
