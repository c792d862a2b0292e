// HDF5 + XDMF trajectories (trajectory.hpp). Every block of HDF5 calls holds maic::hdf5_mutex():
// the HDF5 library is not thread-safe and the core writes results.h5 from another thread.
#include "plugin/trajectory.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <mutex>

#include "maic/errors.hpp"
#include "plugin/hdf5_guard.hpp"

namespace maic::dem_plugin {

namespace {

std::string frame_name(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/frames/%06zu", k);
  return buf;
}

using Lock = Hdf5Guard;

void check(herr_t r, const std::string& what) {
  if (r < 0) throw Error("dem.device trajectory: " + what);
}

void write_array(hid_t loc, const char* name, hid_t type, const void* data, hsize_t rows,
                 hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 0 ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  check(w, std::string("cannot write ") + name);
}

void write_attr(hid_t loc, const char* name, double v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  check(w, std::string("cannot write attribute ") + name);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& base, const dem::System& sys,
                                   double t_on, bool resume)
    : h5_(base.string() + ".h5"), xdmf_(base.string() + ".xdmf"), n_(sys.size()), t_on_(t_on) {
  Lock lock;
  if (resume && std::filesystem::exists(h5_)) {
    file_ = H5Fopen(h5_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) throw Error("dem.device trajectory: cannot reopen " + h5_.string());
    // the frame times already written, in order (the restarted run keeps those before its
    // checkpoint and overwrites the rest)
    for (std::size_t k = 0;; ++k) {
      const std::string g = frame_name(k);
      if (H5Lexists(static_cast<hid_t>(file_), g.c_str(), H5P_DEFAULT) <= 0) break;
      double t = 0.0;
      const hid_t a =
          H5Aopen_by_name(static_cast<hid_t>(file_), g.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
      if (a >= 0) {
        H5Aread(a, H5T_NATIVE_DOUBLE, &t);
        H5Aclose(a);
      }
      times_.push_back(t);
    }
    return;
  }
  file_ = H5Fcreate(h5_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw Error("dem.device trajectory: cannot create " + h5_.string());
  const hid_t f = static_cast<hid_t>(file_);
  std::vector<int> species(static_cast<std::size_t>(n_));
  std::vector<double> radius(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    species[static_cast<std::size_t>(i)] = sys.species_of(i);
    radius[static_cast<std::size_t>(i)] = sys.params().species[sys.species_of(i)].radius;
  }
  write_array(f, "species", H5T_NATIVE_INT, species.data(), static_cast<hsize_t>(n_), 0);
  write_array(f, "radius", H5T_NATIVE_DOUBLE, radius.data(), static_cast<hsize_t>(n_), 0);
  const hid_t g = H5Gcreate2(f, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  check(g < 0 ? -1 : H5Gclose(g), "cannot create /frames");
}

TrajectoryWriter::~TrajectoryWriter() {
  if (file_ >= 0) {
    Lock lock;
    H5Fclose(static_cast<hid_t>(file_));
  }
}

void TrajectoryWriter::write(std::size_t index, const dem::System& sys) {
  const auto n = static_cast<std::size_t>(n_);
  std::vector<double> x(3 * n), v(3 * n), w(3 * n), q(4 * n), axis(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const int id = static_cast<int>(i);
    const Eigen::Quaterniond& o = sys.orientation(id);
    const Eigen::Vector3d ax = o * Eigen::Vector3d::UnitZ();
    for (int d = 0; d < 3; ++d) {
      x[3 * i + d] = sys.position(id)[d];
      v[3 * i + d] = sys.velocity(id)[d];
      w[3 * i + d] = sys.omega(id)[d];
      axis[3 * i + d] = ax[d];
    }
    q[4 * i] = o.w();
    q[4 * i + 1] = o.x();
    q[4 * i + 2] = o.y();
    q[4 * i + 3] = o.z();
  }
  const double t = sys.time() - t_on_;
  {
    Lock lock;
    const hid_t f = static_cast<hid_t>(file_);
    const std::string name = frame_name(index);
    if (H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0)
      check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), "cannot replace " + name);
    const hid_t g = H5Gcreate2(f, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) throw Error("dem.device trajectory: cannot create " + name);
    try {
      write_attr(g, "time", t);
      write_array(g, "position", H5T_NATIVE_DOUBLE, x.data(), n, 3);
      write_array(g, "velocity", H5T_NATIVE_DOUBLE, v.data(), n, 3);
      write_array(g, "angular_velocity", H5T_NATIVE_DOUBLE, w.data(), n, 3);
      write_array(g, "orientation", H5T_NATIVE_DOUBLE, q.data(), n, 4);
      write_array(g, "axis", H5T_NATIVE_DOUBLE, axis.data(), n, 3);
    } catch (...) {
      H5Gclose(g);
      throw;
    }
    H5Gclose(g);
    check(H5Fflush(f, H5F_SCOPE_GLOBAL), "cannot flush " + h5_.string());
  }
  times_.resize(index);
  times_.push_back(t);
  write_xdmf(index + 1);
}

void TrajectoryWriter::write_xdmf(std::size_t frames) const {
  const std::string h5 = h5_.filename().string();
  const std::string n = std::to_string(n_);
  auto item = [&](const std::string& path, const char* cols, const char* type, int precision) {
    return "<DataItem Dimensions=\"" + n + (cols[0] ? std::string(" ") + cols : "") +
           "\" NumberType=\"" + type + "\" Precision=\"" + std::to_string(precision) +
           "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
  };
  const std::filesystem::path tmp = xdmf_.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::trunc);
    os << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
       << "  <Grid Name=\"dem.device\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < frames; ++k) {
      const std::string g = frame_name(k);
      char t[64];
      std::snprintf(t, sizeof t, "%.17g", times_[k]);
      os << "   <Grid Name=\"frame " << k << "\" GridType=\"Uniform\">\n"
         << "    <Time Value=\"" << t << "\"/>\n"
         << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
         << "    <Geometry GeometryType=\"XYZ\">" << item(g + "/position", "3", "Float", 8)
         << "</Geometry>\n";
      for (const char* a : {"velocity", "angular_velocity", "axis"})
        os << "    <Attribute Name=\"" << a << "\" AttributeType=\"Vector\" Center=\"Node\">"
           << item(g + "/" + a, "3", "Float", 8) << "</Attribute>\n";
      os << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">"
         << item("/radius", "", "Float", 8) << "</Attribute>\n"
         << "    <Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">"
         << item("/species", "", "Int", 4) << "</Attribute>\n"
         << "   </Grid>\n";
    }
    os << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!os) throw Error("dem.device trajectory: cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, xdmf_);
}

}  // namespace maic::dem_plugin
