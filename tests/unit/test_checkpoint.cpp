// Checkpoint files read back: a flipped bit in a dataset's data is refused by
// its checksum, in one line naming the file and the dataset.
#include "cs/io/checkpoint.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

TEST(Checkpoint, RoundTripAndAFlippedBitIsRefused) {
  const fs::path dir = cs::test::scratch_dir("checkpoint_checksum");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "checkpoint.h5";
  // A value whose bytes occur once in the file, to find the data by.
  std::vector<double> x = {1.0, 1234.5678901234, 3.0};
  std::vector<int> count = {4, 5, 6};
  {
    cs::io::CheckpointWriter ar(file);
    ar("x", x), ar("count", count);
    ar.commit();
  }
  {
    cs::io::CheckpointReader ar(file);
    std::vector<double> x2;
    std::vector<int> count2;
    ar("x", x2), ar("count", count2);
    EXPECT_EQ(x2, x);
    EXPECT_EQ(count2, count);
  }
  std::vector<char> bytes = bytes_of(file);
  char pattern[sizeof(double)];
  std::memcpy(pattern, &x[1], sizeof pattern);
  const auto at = std::search(bytes.begin(), bytes.end(), pattern, pattern + sizeof pattern);
  ASSERT_NE(at, bytes.end());
  *at = static_cast<char>(*at ^ 0x01);  // the last bit of the mantissa
  write_bytes(file, bytes);
  cs::io::CheckpointReader ar(file);
  std::vector<double> x3;
  try {
    ar("x", x3);
    FAIL() << "a flipped bit was read back as " << x3[1];
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "checkpoint " + file.string() +
                                         ": x does not match its checksum (the file is damaged "
                                         "or was edited)");
  }
  fs::remove_all(dir);
}
