// TableStream (table_stream.hpp): extendible chunked HDF5 datasets, one per column.
#include "plugin/table_stream.hpp"

#include <hdf5.h>

#include <system_error>
#include <vector>

#include "maic/errors.hpp"
#include "plugin/hdf5_guard.hpp"

namespace maic::dem_plugin {

namespace {

// Rows per chunk: 32 kB a float64 column (a chunk is allocated whole: 64k rows made a short
// run's file of a few thousand rows 7 MB)
constexpr hsize_t kChunkRows = 1 << 12;

hid_t string_type() {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

void write_string_attr(hid_t loc, const std::string& name, const std::string& value) {
  const hid_t type = string_type();
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  const herr_t w = a < 0 ? -1 : H5Awrite(a, type, &text);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  if (w < 0) throw Error("cannot write the attribute " + name);
}

// The file type and the memory type of a column's values (the caller closes a string type).
hid_t value_type(ColumnType t) {
  switch (t) {
    case ColumnType::Float64:
      return H5Tcopy(H5T_NATIVE_DOUBLE);
    case ColumnType::Int64:
      return H5Tcopy(H5T_NATIVE_INT64);
    case ColumnType::String:
      return string_type();
  }
  return -1;
}

// Writes n values of c at rows [at, at + n) of the dataset, extending it first.
herr_t append_column(hid_t set, const Column& c, hsize_t at, hsize_t n) {
  const hsize_t end = at + n;
  if (H5Dset_extent(set, &end) < 0) return -1;
  const hid_t file_space = H5Dget_space(set);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &at, nullptr, &n, nullptr);
  const hid_t mem_space = H5Screate_simple(1, &n, nullptr);
  const hid_t type = value_type(c.type());
  herr_t w = -1;
  if (c.type() == ColumnType::String) {
    std::vector<const char*> text;
    for (const auto& s : std::get<std::vector<std::string>>(c.data())) text.push_back(s.c_str());
    w = H5Dwrite(set, type, mem_space, file_space, H5P_DEFAULT, text.data());
  } else if (c.type() == ColumnType::Float64) {
    w = H5Dwrite(set, type, mem_space, file_space, H5P_DEFAULT,
                 std::get<std::vector<double>>(c.data()).data());
  } else {
    w = H5Dwrite(set, type, mem_space, file_space, H5P_DEFAULT,
                 std::get<std::vector<std::int64_t>>(c.data()).data());
  }
  H5Tclose(type);
  H5Sclose(mem_space);
  H5Sclose(file_space);
  return w;
}

bool same_columns(const Table& a, const Table& b) {
  if (a.num_columns() != b.num_columns()) return false;
  for (std::size_t k = 0; k < a.num_columns(); ++k) {
    const Column &x = a.columns()[k], &y = b.columns()[k];
    if (x.name() != y.name() || x.unit() != y.unit() || x.type() != y.type()) return false;
  }
  return true;
}

}  // namespace

TableStream::TableStream(std::filesystem::path file, std::string group, const Table& layout)
    : file_(std::move(file)), part_(file_.string() + ".part"), group_(std::move(group)) {
  Hdf5Guard guard;
  fid_ = H5Fcreate(part_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (fid_ < 0)
    throw Error("cannot create " + part_.string() + " (is its folder there and writable?)");
  gid_ = H5Gcreate2(fid_, group_.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  try {
    if (gid_ < 0) throw Error("cannot create the group " + group_ + " in " + part_.string());
    create_columns(layout);
  } catch (...) {  // the destructor will not run: close and remove here
    for (long long s : sets_) H5Dclose(s);
    if (gid_ >= 0) H5Gclose(gid_);
    H5Fclose(fid_);
    std::error_code ec;
    std::filesystem::remove(part_, ec);
    throw;
  }
}

TableStream::~TableStream() {
  Hdf5Guard guard;
  for (long long s : sets_) H5Dclose(s);
  if (gid_ >= 0) H5Gclose(gid_);
  if (fid_ >= 0) {  // not finished: the run failed; no file that looks whole is left
    H5Fclose(fid_);
    std::error_code ec;
    std::filesystem::remove(part_, ec);
  }
}

void TableStream::create_columns(const Table& t) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  for (const Column& c : t.columns()) {
    const hid_t space = H5Screate_simple(1, &zero, &unlimited);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 1, &kChunkRows);
    const hid_t type = value_type(c.type());
    const hid_t set =
        H5Dcreate2(gid_, c.name().c_str(), type, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Tclose(type);
    H5Pclose(props);
    H5Sclose(space);
    if (set < 0) throw Error("cannot create the column " + c.name() + " in " + part_.string());
    sets_.push_back(set);
    write_string_attr(set, "unit", c.unit());
  }
  layout_ = t;
  layout_.meta.clear();
}

void TableStream::append(const Table& t) {
  Hdf5Guard guard;
  if (!same_columns(layout_, t))
    throw Error("internal: a chunk of " + file_.string() + " has other columns than the first");
  const hsize_t n = t.rows();
  if (n == 0) return;
  for (std::size_t k = 0; k < sets_.size(); ++k)
    if (append_column(sets_[k], t.columns()[k], rows_, n) < 0)
      throw Error("cannot append to the column " + t.columns()[k].name() + " of " + part_.string() +
                  " (disk full?)");
  rows_ += n;
}

void TableStream::finish(const std::map<std::string, std::string>& meta) {
  {
    Hdf5Guard guard;
    for (const auto& [k, v] : meta) write_string_attr(gid_, k, v);
    write_string_attr(gid_, "rows", std::to_string(rows_));
    for (long long s : sets_) H5Dclose(s);
    sets_.clear();
    H5Gclose(gid_);
    gid_ = -1;
    const herr_t closed = H5Fclose(fid_);
    fid_ = -1;
    if (closed < 0) throw Error("cannot close " + part_.string() + " (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(part_, file_, ec);
  if (ec) throw Error("cannot rename " + part_.string() + " to " + file_.string());
}

}  // namespace maic::dem_plugin
