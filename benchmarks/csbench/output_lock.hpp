// An exclusive lock on an output location, so that two csbench processes
// never write one run directory or one sweep at once (they would both run
// every point and trip over each other's renames). The lock is flock(2) on a
// hidden file beside the location, ".<name>.lock": the kernel drops it when
// the holder exits, even by SIGKILL, so a crash never leaves a stale lock.
// The file stays (removing it would race with a second process locking it).
#pragma once

#include <filesystem>

namespace cs::bench {

class OutputLock {
public:
  /// Locks `location` (a run or sweep directory, existing or not); throws
  /// std::runtime_error naming it when another process holds the lock.
  explicit OutputLock(const std::filesystem::path& location);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

private:
  int fd_ = -1;
};

}  // namespace cs::bench
