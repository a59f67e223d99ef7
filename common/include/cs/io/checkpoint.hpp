// Run checkpoints: every state and history variable of a run, as named
// arrays in one HDF5 file, so that a killed run continues bitwise as if it
// had never stopped (docs/design.md, "Checkpoints and restart").
//
//   checkpoint.h5
//     /<name>   one dataset per variable: double, int64, int32 or uint8
//               arrays as HDF5 types (h5py reads them); other plain structs
//               (material states, bonds) as their bytes, attribute
//               "element_bytes" = sizeof the struct. Scalars are arrays of one.
//               Attribute "sha256": the checksum of the elements, checked on
//               reading, so that a damaged or edited file is refused.
//
// The classes that hold state list their variables once, in a member
//   template <class Archive> void checkpoint(Archive& ar) { ar("x", x); … }
// which a CheckpointWriter (saving) and a CheckpointReader (restoring) both
// run, so that saving and restoring cannot list different variables. What a
// deck fixes (materials, options, the kernel) is not saved: a restart builds
// the run from its deck first and then overwrites the state.
//
// A checkpoint holds raw struct bytes and is meant for the binary that wrote
// it; the run's header (impact_checkpoint.hpp) records that binary's commit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace cs::io {

namespace checkpoint_detail {

enum class Kind : int { bytes = 0, f64 = 1, i64 = 2, i32 = 3, u8 = 4 };

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_same_v<T, double>) return Kind::f64;
  else if constexpr (std::is_integral_v<T> && std::is_signed_v<T> && sizeof(T) == 8) return Kind::i64;
  else if constexpr (std::is_integral_v<T> && std::is_signed_v<T> && sizeof(T) == 4) return Kind::i32;
  else if constexpr (std::is_integral_v<T> && sizeof(T) == 1) return Kind::u8;
  else return Kind::bytes;
}

// Plain data only: copied as bytes. Eigen's fixed-size matrices (inside
// mat::PointState) are arrays of doubles without owned resources, but not
// "trivially copyable" to the standard's letter, hence the weaker test.
template <class T>
constexpr bool is_plain() {
  return std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>;
}

}  // namespace checkpoint_detail

class CheckpointWriter {
public:
  /// Writes into `file`.tmp; commit() puts it at `file` in one rename.
  explicit CheckpointWriter(std::filesystem::path file);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  template <class T>
  void operator()(const std::string& name, const std::vector<T>& v) {
    static_assert(checkpoint_detail::is_plain<T>(), "checkpoint: plain data only");
    put(name, v.data(), v.size(), sizeof(T), checkpoint_detail::kind_of<T>());
  }
  template <class T, std::size_t N>
  void operator()(const std::string& name, const std::array<std::vector<T>, N>& a) {
    for (std::size_t k = 0; k < N; ++k) (*this)(name + "." + std::to_string(k), a[k]);
  }
  template <class T, std::enable_if_t<checkpoint_detail::is_plain<T>(), int> = 0>
  void operator()(const std::string& name, const T& scalar) {
    put(name, &scalar, 1, sizeof(T), checkpoint_detail::kind_of<T>());
  }
  void operator()(const std::string& name, const std::string& text) {
    put(name, text.data(), text.size(), 1, checkpoint_detail::Kind::u8);
  }

  /// Closes, syncs and renames the file into place; throws if any write failed.
  void commit();
  static constexpr bool saving = true;

private:
  void put(const std::string& name, const void* data, std::size_t count, std::size_t bytes,
           checkpoint_detail::Kind kind);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class CheckpointReader {
public:
  /// Opens `file`; throws std::runtime_error naming it if it cannot be read.
  explicit CheckpointReader(std::filesystem::path file);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  template <class T>
  void operator()(const std::string& name, std::vector<T>& v) {
    static_assert(checkpoint_detail::is_plain<T>(), "checkpoint: plain data only");
    v.resize(count(name, sizeof(T), checkpoint_detail::kind_of<T>()));
    get(name, v.data(), v.size() * sizeof(T), checkpoint_detail::kind_of<T>());
  }
  template <class T, std::size_t N>
  void operator()(const std::string& name, std::array<std::vector<T>, N>& a) {
    for (std::size_t k = 0; k < N; ++k) (*this)(name + "." + std::to_string(k), a[k]);
  }
  template <class T, std::enable_if_t<checkpoint_detail::is_plain<T>(), int> = 0>
  void operator()(const std::string& name, T& scalar) {
    if (count(name, sizeof(T), checkpoint_detail::kind_of<T>()) != 1)
      fail(name, "holds an array where one value belongs");
    get(name, &scalar, sizeof(T), checkpoint_detail::kind_of<T>());
  }
  void operator()(const std::string& name, std::string& text) {
    text.resize(count(name, 1, checkpoint_detail::Kind::u8));
    get(name, text.data(), text.size(), checkpoint_detail::Kind::u8);
  }

  bool has(const std::string& name) const;
  const std::filesystem::path& file() const;
  [[noreturn]] void fail(const std::string& name, const std::string& why) const;
  /// The same for a fault written "<dataset> <what is wrong>" (restored_fault).
  [[noreturn]] void fail(const std::string& fault) const;
  static constexpr bool saving = false;

private:
  /// Elements in `name`, after checking its kind and element size.
  std::size_t count(const std::string& name, std::size_t bytes, checkpoint_detail::Kind kind) const;
  /// Reads `name` as `kind` into `bytes` bytes at `data`; throws unless it
  /// matches the checksum it was written with.
  void get(const std::string& name, void* data, std::size_t bytes,
           checkpoint_detail::Kind kind) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cs::io
