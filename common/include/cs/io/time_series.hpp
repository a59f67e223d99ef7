// In-memory table of time series (one row per sample, named columns) written
// to HDF5 (one 1-D dataset per column under /series, all the same length) and
// to CSV for quick looks. Both solvers record their histories with it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace cs::io {

class TimeSeries {
public:
  explicit TimeSeries(std::vector<std::string> columns);

  /// Appends one row; `values` must have one entry per column.
  void append(const std::vector<double>& values);

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }
  /// The values of one column; throws std::out_of_range for an unknown name.
  std::vector<double> column(const std::string& name) const;

  /// /series/<column> datasets in `file` (created or truncated), attribute
  /// "units" per column when given via set_units.
  void write_hdf5(const std::filesystem::path& file) const;
  void write_csv(const std::filesystem::path& file) const;

  void set_units(const std::string& column, const std::string& units);

  /// The rows so far (run checkpoints); the columns are the run's own.
  template <class Archive>
  void checkpoint(Archive& ar, const std::string& at) {
    std::vector<double> data = data_;
    std::size_t rows = rows_;
    ar(at + "data", data), ar(at + "rows", rows);
    // Restored only whole and consistent: a failed restart writes the series
    // it has, and rows must match the data they index.
    if (data.size() != rows * columns_.size())
      throw std::runtime_error("checkpoint: the series has " + std::to_string(data.size()) +
                               " values for " + std::to_string(rows) + " rows of " +
                               std::to_string(columns_.size()) + " columns");
    data_ = std::move(data);
    rows_ = rows;
  }

private:
  std::size_t index(const std::string& name) const;
  std::vector<std::string> columns_;
  std::vector<std::string> units_;
  std::vector<double> data_;  // row-major
  std::size_t rows_ = 0;
};

}  // namespace cs::io
