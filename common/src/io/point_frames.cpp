// Point-cloud frames in HDF5 with an XDMF index (see point_frames.hpp). The
// layout follows sph/src/frame_writer.cpp, which it generalises: positions
// in double precision (sub-nm displacements of µm-sized bodies), fields in
// single precision unless asked (half the file size).
#include "cs/io/point_frames.hpp"

#include "cs/io/checkpoint.hpp"
#include "hdf5_handle.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace cs::io {

namespace {

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05zu", k);
  return buf;
}

void write_dataset(hid_t group, const std::string& name, const std::vector<double>& data,
                   std::size_t rows, std::size_t cols, bool single) {
  if (data.size() != rows * cols)
    throw std::invalid_argument("point frame field " + name + ": " + std::to_string(data.size()) +
                                " values for " + std::to_string(rows) + " × " + std::to_string(cols));
  const std::string what = "write the frame field " + name;
  const hsize_t dims[2] = {rows, cols};
  const hdf5::Handle space =
      hdf5::owned(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose, what);
  const hid_t type = single ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
  const hdf5::Handle set = hdf5::owned(
      H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, what);
  if (single) {
    const std::vector<float> f(data.begin(), data.end());
    hdf5::check(H5Dwrite(set.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.data()), what);
  } else {
    hdf5::check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
                what);
  }
}

void write_attribute(hid_t group, const std::string& name, double value) {
  const std::string what = "write the frame attribute " + name;
  const hdf5::Handle space = hdf5::owned(H5Screate(H5S_SCALAR), H5Sclose, what);
  const hdf5::Handle attr = hdf5::owned(
      H5Acreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, what);
  hdf5::check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), what);
}

herr_t collect_attribute(hid_t loc, const char* name, const H5A_info_t*, void* out) {
  double v = 0.0;
  const hid_t attr = H5Aopen(loc, name, H5P_DEFAULT);
  if (attr >= 0 && H5Aread(attr, H5T_NATIVE_DOUBLE, &v) >= 0)
    (*static_cast<std::map<std::string, double>*>(out))[name] = v;
  if (attr >= 0) H5Aclose(attr);
  return 0;
}

herr_t collect_dataset_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

const char* xdmf_type(std::size_t components) {
  switch (components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    default: return "Matrix";
  }
}

}  // namespace

// Read-only and without HDF5's advisory lock (flock): the writer has finished,
// and in a process that started MPI (the FEM reference) the singleton's
// helper process inherits the writer's descriptor, and with it the lock, for
// the life of the process.
hid_t open_for_reading(const std::filesystem::path& file) {
  hdf5::init();
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(fapl, false, true);
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  return f;
}

std::size_t count_point_frames(const std::filesystem::path& file) {
  const hid_t f = open_for_reading(file);
  if (f < 0) throw std::runtime_error("cannot open " + file.string());
  H5G_info_t info{};
  const herr_t rc = H5Gget_info(f, &info);
  H5Fclose(f);
  if (rc < 0) throw std::runtime_error("cannot read the frames of " + file.string());
  return static_cast<std::size_t>(info.nlinks);
}

PointFrame read_point_frame(const std::filesystem::path& file, std::size_t k) {
  const std::string where = file.string() + ":/" + frame_name(k);
  const hid_t f = open_for_reading(file);
  if (f < 0) throw std::runtime_error("cannot open " + file.string());
  const hid_t g = H5Gopen2(f, frame_name(k).c_str(), H5P_DEFAULT);
  if (g < 0) {
    H5Fclose(f);
    throw std::runtime_error("no frame " + where);
  }
  PointFrame frame;
  H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &frame.attributes);
  std::vector<std::string> names;
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_dataset_name, &names);
  bool ok = true;
  for (const std::string& name : names) {
    const hid_t set = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
    const hid_t space = set >= 0 ? H5Dget_space(set) : -1;
    const hssize_t count = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    std::vector<double> values(count > 0 ? static_cast<std::size_t>(count) : 0);
    ok = ok && count >= 0 &&
         H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
    if (space >= 0) H5Sclose(space);
    if (set >= 0) H5Dclose(set);
    if (name == "position")
      frame.position = std::move(values);
    else
      frame.fields[name] = std::move(values);
  }
  H5Gclose(g);
  H5Fclose(f);
  if (!ok) throw std::runtime_error("cannot read " + where);
  frame.n = frame.position.size() / 3;
  return frame;
}

PointFrameWriter::PointFrameWriter(const std::filesystem::path& dir, std::string h5_name,
                                   std::string xdmf_name)
    : dir_(dir), h5_name_(std::move(h5_name)), xdmf_name_(std::move(xdmf_name)) {
  hdf5::init();
}

void PointFrameWriter::create_file() {
  const std::string file = (dir_ / h5_name_).string();
  file_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hdf5::check(file_, "create " + file);
}

void PointFrameWriter::resume(CheckpointReader& ar, const std::string& at) {
  if (file_ >= 0) throw std::logic_error("PointFrameWriter::resume after the first frame");
  // The frame list, one line per frame: "n name:components:double …".
  std::string list;
  ar(at + "times", times_);
  ar(at + "list", list);
  info_.clear();
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    FrameInfo info{0, {}};
    words >> info.n;
    for (std::string w; words >> w;) {
      const auto a = w.rfind(':', w.rfind(':') - 1), b = w.rfind(':');
      info.fields.push_back({w.substr(0, a), std::stoul(w.substr(a + 1, b - a - 1)), w.substr(b + 1) == "1"});
    }
    info_.push_back(std::move(info));
  }
  if (info_.size() != times_.size()) ar.fail(at + "list", "does not list one entry per frame time");
  if (times_.empty()) return;  // nothing to keep: the first frame starts the file afresh
  // The frames the checkpoint lists were flushed whole when written; the one
  // being written when the run was killed may be half there, and deleting it
  // from the file in place can fail on its half-written metadata. So the file
  // is rebuilt: the listed frames copied into a fresh file, which then
  // replaces it (the frames after the checkpoint are dropped with the old file).
  const std::filesystem::path path = dir_ / h5_name_, rebuilt = dir_ / (h5_name_ + ".resume");
  const std::string file = path.string();
  {
    const hdf5::Handle old = hdf5::owned(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                                         H5Fclose, "reopen the frames " + file + " to resume them");
    const hdf5::Handle fresh =
        hdf5::owned(H5Fcreate(rebuilt.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                    H5Fclose, "create " + rebuilt.string());
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const std::string name = frame_name(k);
      if (H5Lexists(old.get(), name.c_str(), H5P_DEFAULT) <= 0)
        throw std::runtime_error("the frames " + file + " lack " + name + ", which the checkpoint lists");
      hdf5::check(H5Ocopy(old.get(), name.c_str(), fresh.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                  "copy " + name + " of " + file + " to resume the frames");
    }
    hdf5::check(H5Fflush(fresh.get(), H5F_SCOPE_GLOBAL), "flush " + rebuilt.string());
  }
  std::filesystem::rename(rebuilt, path);
  file_ = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot reopen the frames " + file + " to resume them");
  write_xdmf();
}

void PointFrameWriter::save(CheckpointWriter& ar, const std::string& at) const {
  std::string list;
  for (const FrameInfo& info : info_) {
    list += std::to_string(info.n);
    for (const FrameInfo::Field& f : info.fields)
      list += ' ' + f.name + ':' + std::to_string(f.components) + ':' + (f.double_precision ? '1' : '0');
    list += '\n';
  }
  ar(at + "times", times_);
  ar(at + "list", list);
}

PointFrameWriter::~PointFrameWriter() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void PointFrameWriter::write(double time, const std::vector<double>& position,
                             const std::vector<PointField>& fields,
                             const std::vector<std::pair<std::string, double>>& attributes) {
  if (file_ < 0) create_file();
  const std::size_t n = position.size() / 3;
  const std::string name = frame_name(times_.size());
  FrameInfo info{n, {}};
  {
    const hdf5::Handle group = hdf5::owned(
        H5Gcreate2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Gclose, "create the frame group " + name);
    write_attribute(group.get(), "time", time);
    for (const auto& [key, value] : attributes) write_attribute(group.get(), key, value);
    write_dataset(group.get(), "position", position, n, 3, false);
    for (const PointField& f : fields) {
      write_dataset(group.get(), f.name, f.values, n, f.components, !f.double_precision);
      info.fields.push_back({f.name, f.components, f.double_precision});
    }
  }
  hdf5::check(H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL),
              "flush " + (dir_ / h5_name_).string());
  times_.push_back(time);
  info_.push_back(std::move(info));
  write_xdmf();
}

void PointFrameWriter::write_xdmf() const {
  if (xdmf_name_.empty()) return;
  const std::filesystem::path tmp = dir_ / (xdmf_name_ + ".tmp");
  {
    std::ofstream x(tmp);
    x.precision(12);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"points\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const std::string g = frame_name(k);
      const std::size_t n = info_[k].n;
      const auto item = [&](const std::string& field, std::size_t cols, bool dbl) {
        const std::string dims = std::to_string(n) + (cols > 1 ? " " + std::to_string(cols) : "");
        return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"" +
               (dbl ? "8" : "4") + "\" Format=\"HDF\">" + h5_name_ + ":/" + g + "/" + field +
               "</DataItem>";
      };
      x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times_[k] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << item("position", 3, true) << "</Geometry>\n";
      for (const FrameInfo::Field& f : info_[k].fields)
        x << "    <Attribute Name=\"" << f.name << "\" AttributeType=\"" << xdmf_type(f.components)
          << "\" Center=\"Node\">" << item(f.name, f.components, f.double_precision)
          << "</Attribute>\n";
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    x.close();
    if (!x) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + (dir_ / xdmf_name_).string() + " (disk full?)");
    }
  }
  std::filesystem::rename(tmp, dir_ / xdmf_name_);
}

}  // namespace cs::io
