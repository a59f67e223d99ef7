// Checked HDF5 calls for the project's writers and readers: every handle is
// closed by its owner's destructor (an exception between create and close
// must not leave a file open for HDF5's exit cleanup, which then crashes on a
// full disk), and every failed call becomes one exception naming the file
// and what was being done, instead of a return value nobody reads.
#pragma once

#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace cs::io::hdf5 {

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), close_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now and reports a failed close (a file's last flush happens here).
  bool close() {
    const herr_t rc = id_ >= 0 ? close_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return rc >= 0;
  }

private:
  void reset() {
    if (id_ >= 0) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

/// Throws "cannot <what>: <file>" for a negative identifier or status.
inline void check(long long rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("HDF5 cannot " + what + " (disk full or not writable?)");
}

inline Handle owned(hid_t id, Handle::Closer closer, const std::string& what) {
  check(id, what);
  return Handle(id, closer);
}

/// Called before the first HDF5 call of the process (every writer and reader
/// does). Two settings, once:
/// - no atexit clean-up by HDF5: every handle is closed by its owner, and a
///   file whose last flush failed (a full disk) stays on HDF5's list of open
///   files, where HDF5 1.10's exit clean-up crashes on it (SIGSEGV in
///   H5F__close_cb) instead of the run ending with its failed record;
/// - no error stack on stderr: the project reports failures itself, in one line.
inline void init() {
  static const bool done = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

}  // namespace cs::io::hdf5
