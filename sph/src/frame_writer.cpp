#include "cs/sph/frame_writer.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace cs::sph {

namespace {

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05zu", k);
  return buf;
}

// Positions are stored in double precision (sub-nm displacements of µm-sized
// particles), the fields in single precision (half the file size).
void write_dataset(hid_t group, const char* name, const std::vector<double>& data,
                   std::size_t rows, std::size_t cols, bool single) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t type = single ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(std::string("cannot create frame dataset ") + name);
  if (single) {
    const std::vector<float> f(data.begin(), data.end());
    H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.data());
  } else {
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  }
  H5Dclose(set);
  H5Sclose(space);
}

}  // namespace

FrameWriter::FrameWriter(const std::filesystem::path& dir) : dir_(dir) {
  const std::string file = (dir / "frames.h5").string();
  file_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + file);
  write_xdmf();
}

FrameWriter::~FrameWriter() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void FrameWriter::write(const ParticleData& p, double time) {
  const std::size_t n = p.size();
  const std::string name = frame_name(times_.size());
  const hid_t group = H5Gcreate2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) throw std::runtime_error("cannot create frame group " + name);
  {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr =
        H5Acreate2(group, "time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &time);
    H5Aclose(attr);
    H5Sclose(space);
  }
  std::vector<double> v3(3 * n), v6(6 * n), v1(n);
  for (std::size_t i = 0; i < n; ++i) {
    v3[3 * i] = p.x[i];
    v3[3 * i + 1] = p.y[i];
    v3[3 * i + 2] = 0.0;
  }
  write_dataset(group, "position", v3, n, 3, false);
  for (std::size_t i = 0; i < n; ++i) {
    v3[3 * i] = p.vx[i];
    v3[3 * i + 1] = p.vy[i];
    v3[3 * i + 2] = 0.0;
  }
  write_dataset(group, "velocity", v3, n, 3, true);
  // XDMF Tensor6 order: xx, xy, xz, yy, yz, zz.
  for (std::size_t i = 0; i < n; ++i) {
    const mat::Mat3& s = p.state[i].s;
    const double row[6] = {s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)};
    for (int k = 0; k < 6; ++k) v6[6 * i + static_cast<std::size_t>(k)] = row[k];
  }
  write_dataset(group, "deviatoric_stress", v6, n, 6, true);
  const auto scalar = [&](const char* field, auto get) {
    for (std::size_t i = 0; i < n; ++i) v1[i] = get(i);
    write_dataset(group, field, v1, n, 1, true);
  };
  scalar("pressure", [&](std::size_t i) { return p.state[i].p; });
  scalar("density", [&](std::size_t i) { return p.rho[i]; });
  scalar("eqps", [&](std::size_t i) { return p.state[i].eqps; });
  scalar("temperature", [&](std::size_t i) { return p.state[i].T; });
  scalar("damage", [&](std::size_t i) { return p.state[i].damage; });
  scalar("body", [&](std::size_t i) { return static_cast<double>(p.body[i]); });
  H5Gclose(group);
  H5Fflush(static_cast<hid_t>(file_), H5F_SCOPE_GLOBAL);
  times_.push_back(time);
  sizes_.push_back(n);
  write_xdmf();
}

void FrameWriter::write_xdmf() const {
  const std::filesystem::path tmp = dir_ / "frames.xdmf.tmp";
  {
    std::ofstream x(tmp);
    x.precision(12);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const std::string g = frame_name(k);
      const std::size_t n = sizes_[k];
      const auto item = [&](const std::string& field, std::size_t cols) {
        std::string dims = std::to_string(n) + (cols > 1 ? " " + std::to_string(cols) : "");
        const char* precision = field == "position" ? "8" : "4";
        return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"" +
               precision + "\" Format=\"HDF\">frames.h5:/" + g + "/" + field + "</DataItem>";
      };
      x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times_[k] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << item("position", 3) << "</Geometry>\n";
      const auto attribute = [&](const char* field, const char* type, std::size_t cols) {
        x << "    <Attribute Name=\"" << field << "\" AttributeType=\"" << type
          << "\" Center=\"Node\">" << item(field, cols) << "</Attribute>\n";
      };
      attribute("velocity", "Vector", 3);
      attribute("deviatoric_stress", "Tensor6", 6);
      attribute("pressure", "Scalar", 1);
      attribute("density", "Scalar", 1);
      attribute("eqps", "Scalar", 1);
      attribute("temperature", "Scalar", 1);
      attribute("damage", "Scalar", 1);
      attribute("body", "Scalar", 1);
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, dir_ / "frames.xdmf");
}

}  // namespace cs::sph
