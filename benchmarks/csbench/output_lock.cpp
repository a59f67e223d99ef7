#include "output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace cs::bench {

OutputLock::OutputLock(const std::filesystem::path& location) {
  const std::filesystem::path full = std::filesystem::absolute(location).lexically_normal();
  const std::filesystem::path parent = full.parent_path();
  std::filesystem::create_directories(parent);
  const std::filesystem::path file = parent / ("." + full.filename().string() + ".lock");
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot create the lock " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw std::runtime_error("another csbench is writing " + location.string() +
                               " (it holds " + file.string() + "); wait for it or pick another --out");
    throw std::runtime_error("cannot lock " + file.string() + ": " + std::strerror(err));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

}  // namespace cs::bench
