// Time-series table and its HDF5/CSV writers (see time_series.hpp).
#include "cs/io/time_series.hpp"

#include "io/hdf5_handle.hpp"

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
  hdf5::init();
  const std::string name = file.string();
  hdf5::Handle f = hdf5::owned(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                               H5Fclose, "create " + name);
  {
    const hdf5::Handle g =
        hdf5::owned(H5Gcreate2(f.get(), "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    H5Gclose, "create /series in " + name);
    const hsize_t n = rows_;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const std::string what = "write /series/" + columns_[c] + " in " + name;
      const std::vector<double> col = column(columns_[c]);
      const hdf5::Handle space = hdf5::owned(H5Screate_simple(1, &n, nullptr), H5Sclose, what);
      const hdf5::Handle ds =
          hdf5::owned(H5Dcreate2(g.get(), columns_[c].c_str(), H5T_NATIVE_DOUBLE, space.get(),
                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose, what);
      if (n > 0)
        hdf5::check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col.data()),
                    what);
      if (units_[c].empty()) continue;
      const hdf5::Handle str = hdf5::owned(H5Tcopy(H5T_C_S1), H5Tclose, what);
      hdf5::check(H5Tset_size(str.get(), units_[c].size()), what);
      const hdf5::Handle aspace = hdf5::owned(H5Screate(H5S_SCALAR), H5Sclose, what);
      const hdf5::Handle attr =
          hdf5::owned(H5Acreate2(ds.get(), "units", str.get(), aspace.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose, what);
      hdf5::check(H5Awrite(attr.get(), str.get(), units_[c].c_str()), what);
    }
  }
  if (!f.close()) throw std::runtime_error("HDF5 cannot finish " + name + " (disk full?)");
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
  out.close();  // the stream's state after the last flush is what tells a full disk
  if (!out) throw std::runtime_error("cannot write " + file.string() + " (disk full?)");
}

}  // namespace cs::io
