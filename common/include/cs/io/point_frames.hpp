// Field frames of point clouds in one HDF5 file, the layout that
// benchmarks/analysis/compare_plots.py and sweep_figures.py read:
//
//   frames.h5
//     frame_00000/            attribute "time" [s]
//       position              n × 3, double (x, y, 0 in 2D)
//       <field>               n (scalar), n × 3 (vector) or n × 6 (Tensor6:
//                             xx, xy, xz, yy, yz, zz), float unless asked
//     frame_00001/ …
//
// with, optionally, an XDMF index (Polyvertex topology, one temporal
// collection) that ParaView opens. The SPH solver's particles and the FEM
// reference's nodes are written the same way, so the comparison scripts read
// both without knowing the method. The file stays open between frames and is
// flushed after each, so a run cut short leaves the frames written so far.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cs::io {

class CheckpointReader;
class CheckpointWriter;

/// One named point field of a frame: `components` values per point (1, 3 or 6).
struct PointField {
  std::string name;
  std::size_t components = 1;
  std::vector<double> values;  ///< n × components, row-major
  bool double_precision = false;
};

/// One frame read back: position (n × 3), every field as double, every scalar attribute.
struct PointFrame {
  std::size_t n = 0;
  std::vector<double> position;
  std::map<std::string, std::vector<double>> fields;
  std::map<std::string, double> attributes;  ///< "time" among them
};

/// Number of frames in a frames.h5.
std::size_t count_point_frames(const std::filesystem::path& file);
/// Reads frame k of a frames.h5 (throws std::runtime_error naming the file).
PointFrame read_point_frame(const std::filesystem::path& file, std::size_t k);

class PointFrameWriter {
public:
  /// Writes dir/h5_name, created (truncated) at the first frame; the XDMF
  /// index dir/xdmf_name is rewritten after each frame unless xdmf_name is empty.
  explicit PointFrameWriter(const std::filesystem::path& dir, std::string h5_name = "frames.h5",
                            std::string xdmf_name = "frames.xdmf");
  ~PointFrameWriter();
  PointFrameWriter(const PointFrameWriter&) = delete;
  PointFrameWriter& operator=(const PointFrameWriter&) = delete;

  /// Appends frame_<k> with `position` (n × 3), the fields (each n × its
  /// components) and scalar attributes of the frame beside "time".
  void write(double time, const std::vector<double>& position, const std::vector<PointField>& fields,
             const std::vector<std::pair<std::string, double>>& attributes = {});

  std::size_t frames() const { return times_.size(); }
  /// The frame list (times, sizes, fields) into a checkpoint under `at`.
  void save(CheckpointWriter& ar, const std::string& at) const;
  /// After a restart, before the first frame: continues dir/h5_name with the
  /// frames listed in the checkpoint `ar` under `at` (save()), copied into a
  /// fresh file that replaces it (those written after the checkpoint, one of
  /// them perhaps half-written by a killed run, are dropped), and rewrites
  /// the XDMF index.
  void resume(CheckpointReader& ar, const std::string& at);

private:
  void create_file();
  void write_xdmf() const;
  std::filesystem::path dir_;
  std::string h5_name_, xdmf_name_;
  long long file_ = -1;  // hid_t, kept out of this header
  struct FrameInfo {
    std::size_t n;
    struct Field {
      std::string name;
      std::size_t components;
      bool double_precision;
    };
    std::vector<Field> fields;
  };
  std::vector<double> times_;
  std::vector<FrameInfo> info_;
};

}  // namespace cs::io
