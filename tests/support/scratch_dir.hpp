// A scratch directory that belongs to the running test alone.
//
// ctest runs every discovered test as its own process, several at once, so
// two tests of one fixture that used one fixed path under /tmp removed each
// other's files (a CI race: Compare.UnreadableSummaryIsAFailedRow). The
// name carries the test's suite and name and the process id. The path is
// returned absent (a run may want to create its output directory itself).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace cs::test {

inline std::filesystem::path scratch_dir(const std::string& tag) {
  std::string name = "cs_" + tag;
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
    name += std::string("_") + info->test_suite_name() + "." + info->name();
  name += "_" + std::to_string(::getpid());
  for (char& ch : name)
    if (ch == '/') ch = '_';  // parameterised tests are named "Suite/Name/0"
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace cs::test
