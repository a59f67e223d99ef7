// Time-series table and its HDF5/CSV writers (see time_series.hpp).
#include "cs/io/time_series.hpp"

#include <hdf5.h>

#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace cs::io {

TimeSeries::TimeSeries(std::vector<std::string> columns)
    : columns_(std::move(columns)), units_(columns_.size()) {}

void TimeSeries::append(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("TimeSeries::append: " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  data_.insert(data_.end(), values.begin(), values.end());
  ++rows_;
}

std::size_t TimeSeries::index(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return i;
  throw std::out_of_range("TimeSeries: no column '" + name + "'");
}

std::vector<double> TimeSeries::column(const std::string& name) const {
  const std::size_t c = index(name);
  std::vector<double> out(rows_);
  for (std::size_t r = 0; r < rows_; ++r) out[r] = data_[r * columns_.size() + c];
  return out;
}

void TimeSeries::set_units(const std::string& column, const std::string& units) {
  units_[index(column)] = units;
}

void TimeSeries::write_hdf5(const std::filesystem::path& file) const {
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot create " + file.string());
  const hid_t g = H5Gcreate2(f, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t n = rows_;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const std::vector<double> col = column(columns_[c]);
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(g, columns_[c].c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT);
    if (n > 0) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col.data());
    if (!units_[c].empty()) {
      const hid_t str = H5Tcopy(H5T_C_S1);
      H5Tset_size(str, units_[c].size());
      const hid_t aspace = H5Screate(H5S_SCALAR);
      const hid_t attr = H5Acreate2(ds, "units", str, aspace, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(attr, str, units_[c].c_str());
      H5Aclose(attr);
      H5Sclose(aspace);
      H5Tclose(str);
    }
    H5Dclose(ds);
    H5Sclose(space);
  }
  H5Gclose(g);
  H5Fclose(f);
}

void TimeSeries::write_csv(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << '\n' << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c)
      out << (c ? "," : "") << data_[r * columns_.size() + c];
    out << '\n';
  }
}

}  // namespace cs::io
