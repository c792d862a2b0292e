// HDF5 storage of datums, results and cache entries; the layout is described in
// hdf5_store.hpp. Table groups carry their column order in the `columns` attribute, the column
// names joined by "\n" (an empty string for a zero-column table), because HDF5 lists links by
// name, not by creation order. Every string is variable-length UTF-8, so h5py reads it as str.
#include "hdf5_store.hpp"
#include "provenance_tables.hpp"
#include "seal.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include <algorithm>
#include <mutex>
#include <optional>
#include <utility>

#include "maic/errors.hpp"
#include "maic/hdf5_lock.hpp"

std::mutex& maic::hdf5_mutex() {
  static std::mutex m;
  return m;
}

namespace maic::h5 {

namespace {

namespace fs = std::filesystem;

// Reads the innermost (most specific) message of the current error stack.
herr_t innermost(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err->desc) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

std::string path_of(hid_t loc, std::string_view name) {
  std::string parent(std::max<ssize_t>(H5Iget_name(loc, nullptr, 0), 0) + 1, '\0');
  parent.resize(std::max<ssize_t>(H5Iget_name(loc, parent.data(), parent.size()), 0));
  if (name.empty()) return parent;
  return (parent.empty() || parent.back() == '/' ? parent : parent + "/") + std::string(name);
}

// HDF5 keeps its error stack only until the next API call, so the detail is read first.
[[noreturn]] void fail(std::string what, hid_t loc = -1, std::string_view name = {}) {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &detail);
  if (loc >= 0) what += " '" + path_of(loc, name) + "'";
  if (!detail.empty()) what += " (" + detail + ")";
  throw Error(what);
}

void ok(herr_t r, const char* what, hid_t loc = -1, std::string_view name = {}) {
  if (r < 0) fail(what, loc, name);
}

template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle(hid_t id, const char* what, hid_t loc = -1, std::string_view name = {}) : id_(id) {
    if (id_ < 0) fail(what, loc, name);
  }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, -1)) {}
  Handle& operator=(Handle&&) = delete;
  ~Handle() { close(); }
  operator hid_t() const { return id_; }
  herr_t close() { return id_ < 0 ? 0 : Close(std::exchange(id_, -1)); }

 private:
  hid_t id_;
};
using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Space = Handle<H5Sclose>;
using Type = Handle<H5Tclose>;
using Attr = Handle<H5Aclose>;
using Plist = Handle<H5Pclose>;
using Object = Handle<H5Oclose>;

// Serialises this module's use of HDF5 (a non-threadsafe build must not be entered twice, and
// two threads writing the same file would share a temporary name) and silences HDF5's own
// printing of error stacks: every failure becomes a maic::Error instead.
class Session {
 public:
  Session() : lock_(maic::hdf5_mutex()) {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Session() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  std::lock_guard<std::mutex> lock_;
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

Type utf8_string() {
  Type t(H5Tcopy(H5T_C_S1), "cannot create string type");
  if (H5Tset_size(t, H5T_VARIABLE) < 0 || H5Tset_cset(t, H5T_CSET_UTF8) < 0)
    fail("cannot create string type");
  return t;
}

// File types are fixed little-endian so that files are the same on every host.
struct NumType {
  hid_t file, mem;
};
template <class T>
NumType num_type() {
  if constexpr (std::is_same_v<T, double>) return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
  if constexpr (std::is_same_v<T, std::int64_t>) return {H5T_STD_I64LE, H5T_NATIVE_INT64};
  if constexpr (std::is_same_v<T, std::uint64_t>) return {H5T_STD_U64LE, H5T_NATIVE_UINT64};
}

// Names become HDF5 link names; these would be misread as paths or break the `columns` list.
const std::string& checked_name(const std::string& name, const char* what) {
  if (name.empty() || name == "." || name.find_first_of("/\n", 0) != std::string::npos ||
      name.find('\0') != std::string::npos)
    throw Error(std::string("invalid ") + what + " name '" + name +
                "' (empty, '.', or containing '/', newline or NUL)");
  return name;
}

// Transfer properties for one H5Dwrite/H5Dread of `elements` elements. HDF5 converts
// variable-length strings through a type-conversion and a background buffer that it allocates,
// zero-filled, on every call: 1 MiB each by default, so 2 MiB of memset (and page faults) for a
// dataset holding one string. Sized to the data instead (32 bytes an element, which holds any
// element type written here, at least 4 KiB, at most the 1 MiB default), the bytes in the file
// are the same; large datasets are still converted in 1 MiB pieces as before.
Plist transfer_plist(std::size_t elements) {
  constexpr std::size_t kDefaultBuffer = 1 << 20;  // H5D_TEMP_BUF_SIZE
  Plist p(H5Pcreate(H5P_DATASET_XFER), "cannot create property list");
  const std::size_t size =
      std::clamp<std::size_t>(std::min(elements, kDefaultBuffer) * 32, 4096, kDefaultBuffer);
  ok(H5Pset_buffer(p, size, nullptr, nullptr), "cannot set the conversion buffer size");
  return p;
}

// The property lists every created object shares; object time tracking is off everywhere so
// that identical data gives identical bytes.
class Writer {
 public:
  Writer()
      : lcpl_(H5Pcreate(H5P_LINK_CREATE), "cannot create property list"),
        acpl_(H5Pcreate(H5P_ATTRIBUTE_CREATE), "cannot create property list"),
        gcpl_(H5Pcreate(H5P_GROUP_CREATE), "cannot create property list"),
        dcpl_(H5Pcreate(H5P_DATASET_CREATE), "cannot create property list"),
        small_xfer_(transfer_plist(1)),
        str_(utf8_string()) {
    if (H5Pset_char_encoding(lcpl_, H5T_CSET_UTF8) < 0 ||
        H5Pset_char_encoding(acpl_, H5T_CSET_UTF8) < 0 ||
        H5Pset_obj_track_times(gcpl_, false) < 0 || H5Pset_obj_track_times(dcpl_, false) < 0 ||
        H5Pset_layout(dcpl_, H5D_CONTIGUOUS) < 0)
      fail("cannot set up property lists");
  }

  Group group(hid_t loc, const std::string& name) {
    return Group(H5Gcreate2(loc, name.c_str(), lcpl_, gcpl_, H5P_DEFAULT), "cannot create group",
                 loc, name);
  }

  // A 0-d dataset when n is empty, else a 1-d one of n elements.
  Dataset dataset(hid_t loc, const std::string& name, hid_t ftype, hid_t mtype, const void* data,
                  std::optional<hsize_t> n) {
    Space space(n ? H5Screate_simple(1, &*n, nullptr) : H5Screate(H5S_SCALAR),
                "cannot create dataspace for", loc, name);
    Dataset ds(H5Dcreate2(loc, name.c_str(), ftype, space, lcpl_, dcpl_, H5P_DEFAULT),
               "cannot create dataset", loc, name);
    if (!n || *n > 0) {
      // the smallest buffer serves up to 128 elements: made once, not for every dataset
      const std::size_t elements = n.value_or(1);
      ok(H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL,
                  elements <= 128 ? hid_t{small_xfer_} : hid_t{transfer_plist(elements)}, data),
         "cannot write dataset", loc, name);
    }
    return ds;
  }
  template <class T>
  Dataset numbers(hid_t loc, const std::string& name, const T* v, std::optional<hsize_t> n) {
    return dataset(loc, name, num_type<T>().file, num_type<T>().mem, v, n);
  }
  // Variable-length C strings stop at a NUL byte; strict callers refuse such strings instead.
  Dataset strings(hid_t loc, const std::string& name, const std::string* v,
                  std::optional<hsize_t> n, bool strict = false) {
    std::vector<const char*> ptrs;
    for (std::size_t i = 0; i < n.value_or(1); ++i)
      ptrs.push_back((strict ? no_nul(v[i], loc, name) : v[i]).c_str());
    return dataset(loc, name, str_, str_, ptrs.data(), n);
  }

  void attr(hid_t obj, const std::string& name, hid_t ftype, hid_t mtype, const void* data) {
    Space space(H5Screate(H5S_SCALAR), "cannot create dataspace for attribute", obj, name);
    Attr a(H5Acreate2(obj, name.c_str(), ftype, space, acpl_, H5P_DEFAULT),
           "cannot create attribute", obj, name);
    ok(H5Awrite(a, mtype, data), "cannot write attribute", obj, name);
  }
  void attr(hid_t obj, const std::string& name, const std::string& value, bool strict = false) {
    const char* p = (strict ? no_nul(value, obj, name) : value).c_str();
    attr(obj, name, str_, str_, &p);
  }
  template <class T>
  void attr_num(hid_t obj, const std::string& name, T v) {
    attr(obj, name, num_type<T>().file, num_type<T>().mem, &v);
  }

 private:
  static const std::string& no_nul(const std::string& s, hid_t loc, const std::string& name) {
    if (s.find('\0') == std::string::npos) return s;
    throw Error("a string in '" + path_of(loc, name) + "' contains a NUL byte");
  }

  Plist lcpl_, acpl_, gcpl_, dcpl_, small_xfer_;
  Type str_;
};

void write_datum(Writer& w, hid_t parent, const std::string& name, const Datum& datum) {
  checked_name(name, "port");
  if (const auto* s = std::get_if<Scalar>(&datum)) {
    Dataset ds = w.numbers(parent, name, &s->value, std::nullopt);
    w.attr(ds, "kind", "scalar");
    w.attr(ds, "unit", s->unit, true);
    return;
  }
  const auto& table = std::get<Table>(datum);
  Group g = w.group(parent, name);
  std::string columns;
  for (const auto& c : table.columns())
    columns += (columns.empty() ? "" : "\n") + checked_name(c.name(), "column");
  w.attr(g, "kind", "table");
  w.attr(g, "columns", columns);
  for (const auto& [key, value] : table.meta) w.attr(g, "meta:" + key, value, true);
  for (const auto& c : table.columns()) {
    Dataset ds = std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, std::string>)
            return w.strings(g, c.name(), v.data(), v.size(), true);
          else
            return w.numbers(g, c.name(), v.data(), v.size());
        },
        c.data());
    w.attr(ds, "unit", c.unit(), true);
  }
}

// A provenance table, in the form of an output table (write_datum) with uint64 columns allowed.
void write_prov_table(Writer& w, hid_t parent, const ProvTable& t) {
  Group g = w.group(parent, t.name);
  std::string columns;
  for (const auto& c : t.columns) columns += (columns.empty() ? "" : "\n") + c.name;
  w.attr(g, "kind", "table");
  w.attr(g, "columns", columns);
  for (const auto& c : t.columns) {
    Dataset ds = std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, std::string>)
            return w.strings(g, c.name, v.data(), v.size());
          else
            return w.numbers(g, c.name, v.data(), v.size());
        },
        c.data);
    w.attr(ds, "unit", c.unit);
  }
}

// results.h5 format 2 (docs/writing-workflows.md, "results.h5"): every output is a row of the
// table /outputs, a scalar's value and unit in the row itself, a table's data in the group
// /nodes/<node>/<port>. Format 1 (maic before 2026-12-21, no format attribute) made each scalar
// a dataset with two attributes in a group per node: four HDF5 objects a node, half of the
// instructions a node of a run of small nodes took (docs/performance.md); the index is a fixed
// number of objects however many nodes there are.
constexpr const char* kFormatAttr = "maic_results_format";
constexpr std::int64_t kResultsFormat = 2;
// The `kind` of a row of /outputs. A finished node without outputs has one row of kind "none"
// (empty port), so that a reader can tell it from a node that did not finish.
constexpr const char* kScalarRow = "scalar";
constexpr const char* kTableRow = "table";
constexpr const char* kNoOutputsRow = "none";

// /outputs: node, port, kind, value (a scalar's, NaN for a table) and unit (a scalar's, "" for a
// table), one row per output in the order of the nodes' and ports' names.
ProvTable outputs_table(const std::map<std::string, DatumMap>& outputs) {
  std::vector<std::string> node, port, kind, unit;
  std::vector<double> value;
  auto row = [&](const std::string& n, const std::string& p, const char* k, double v,
                 const std::string& u) {
    node.push_back(n);
    port.push_back(p);
    kind.emplace_back(k);
    value.push_back(v);
    unit.push_back(u);
  };
  const double no_value = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [n, datums] : outputs) {
    checked_name(n, "node");
    if (datums.empty()) row(n, "", kNoOutputsRow, no_value, "");
    for (const auto& [p, datum] : datums) {
      checked_name(p, "port");
      if (const auto* s = std::get_if<Scalar>(&datum)) {
        if (s->unit.find('\0') != std::string::npos)
          throw Error("the unit of '" + n + "." + p + "' contains a NUL byte");
        row(n, p, kScalarRow, s->value, s->unit);
      } else {
        row(n, p, kTableRow, no_value, "");
      }
    }
  }
  return {"outputs",
          {{"node", "", std::move(node)},
           {"port", "", std::move(port)},
           {"kind", "", std::move(kind)},
           {"value", "1", std::move(value)},  // in the row's unit
           {"unit", "", std::move(unit)}}};
}

// /nodes/<node>/<port> for the table outputs only: a node with none has no group.
void write_output_tables(Writer& w, hid_t file, const std::map<std::string, DatumMap>& outputs) {
  Group nodes = w.group(file, "nodes");
  for (const auto& [node, datums] : outputs) {
    const bool has_table = std::any_of(datums.begin(), datums.end(), [](const auto& d) {
      return std::holds_alternative<Table>(d.second);
    });
    if (!has_table) continue;
    Group g = w.group(nodes, node);
    for (const auto& [port, datum] : datums)
      if (std::holds_alternative<Table>(datum)) write_datum(w, g, port, datum);
  }
}

// Writes `bytes` to `path`, or throws with the system's reason (ENOSPC, EFBIG, EIO, ...).
void write_file_bytes(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot create '" + path.string() + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      throw Error(fmt::format("cannot write '{}' ({} of {} bytes written): {}", path.string(), done,
                              bytes.size(), std::strerror(err)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    throw Error("cannot close '" + path.string() + "': " + std::strerror(errno));
}

// Builds the file in memory (HDF5's core driver, no backing store), then writes its bytes to
// `file` + ".tmp-<pid>" and renames that into place, so readers never see a partial file. HDF5
// itself never touches the disk: a full disk fails the plain write below with its errno, where
// a failed flush inside HDF5 left a file open that crashed HDF5's exit handler (issue 16 item
// 6). The price: while it is written the file is held in memory twice (HDF5's image and the
// copy taken from it), e.g. 40 MB for a 20 MB results file. A sealed file has a user block with
// its checksum (seal.hpp).
template <class Body>
void write_atomically(const fs::path& file, const char* what, bool sealed, Body&& body) {
  fs::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid());
  try {
    std::string image;
    {
      Writer w;
      Plist fcpl(H5Pcreate(H5P_FILE_CREATE), "cannot create property list");
      ok(H5Pset_obj_track_times(fcpl, false), "cannot disable time tracking");  // root group
      if (sealed) ok(H5Pset_userblock(fcpl, kSealBlock), "cannot reserve the user block");
      Plist fapl(H5Pcreate(H5P_FILE_ACCESS), "cannot create property list");
      ok(H5Pset_fapl_core(fapl, std::size_t{1} << 20, false), "cannot select the core driver");
      File f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, fapl),
             ("cannot create '" + tmp.string() + "'").c_str());
      body(w, static_cast<hid_t>(f));
      ok(H5Fflush(f, H5F_SCOPE_GLOBAL), "cannot flush");
      const ssize_t size = H5Fget_file_image(f, nullptr, 0);
      if (size < 0) fail("cannot take the file's image");
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(f, image.data(), image.size()) != size)
        fail("cannot take the file's image");
      if (f.close() < 0) fail("cannot close '" + tmp.string() + "'");
    }
    if (sealed) seal_image(image);
    write_file_bytes(tmp, image);
    fs::rename(tmp, file);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(std::string("cannot write ") + what + " '" + file.string() + "': " + e.what());
  }
}

// ---- reading

[[noreturn]] void malformed(hid_t obj, const std::string& why) {
  throw Error("malformed '" + path_of(obj, "") + "': " + why);
}

// Reads n variable-length strings from a dataset or an attribute.
std::vector<std::string> read_strings(hid_t obj, bool is_attr, hid_t type, hid_t space,
                                      std::size_t n, std::string_view name) {
  std::vector<std::string> out;
  if (n == 0) return out;
  if (H5Tis_variable_str(type) <= 0) malformed(obj, "strings must be variable-length");
  std::vector<char*> buf(n, nullptr);
  herr_t r = is_attr ? H5Aread(obj, type, buf.data())
                     : H5Dread(obj, type, H5S_ALL, H5S_ALL, transfer_plist(n), buf.data());
  if (r < 0) fail("cannot read", obj, is_attr ? name : "");
  for (char* s : buf) out.emplace_back(s ? s : "");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, buf.data());
  return out;
}

std::string attr_string(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0)
    throw Error("'" + path_of(obj, "") + "' has no attribute '" + name + "'");
  Attr a(H5Aopen(obj, name, H5P_DEFAULT), "cannot open attribute", obj, name);
  Type t(H5Aget_type(a), "cannot read type of attribute", obj, name);
  Space s(H5Aget_space(a), "cannot read dataspace of attribute", obj, name);
  if (H5Tget_class(t) != H5T_STRING || H5Sget_simple_extent_npoints(s) != 1)
    throw Error("attribute '" + std::string(name) + "' of '" + path_of(obj, "") +
                "' is not a single string");
  return read_strings(a, true, t, s, 1, name).front();
}

std::vector<std::string> attr_names(hid_t obj) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    try {
      static_cast<std::vector<std::string>*>(out)->emplace_back(name);
      return 0;
    } catch (...) {
      return -1;
    }
  };
  ok(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
     "cannot list attributes of", obj);
  return names;
}

Column read_column(hid_t table, const std::string& name) {
  Dataset ds(H5Dopen2(table, name.c_str(), H5P_DEFAULT), "cannot open column", table, name);
  Space space(H5Dget_space(ds), "cannot read dataspace of", ds);
  Type type(H5Dget_type(ds), "cannot read type of", ds);
  if (H5Sget_simple_extent_ndims(space) != 1) malformed(ds, "a column must be 1-d");
  auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  auto numbers = [&](auto zero) {
    std::vector<decltype(zero)> v(n);
    if (n > 0)
      ok(H5Dread(ds, num_type<decltype(zero)>().mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
         "cannot read", ds);
    return Column::Data(std::move(v));
  };
  Column::Data data;
  H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_FLOAT)
    data = numbers(double{});
  else if (cls == H5T_INTEGER)
    data = numbers(std::int64_t{});
  else if (cls == H5T_STRING)
    data = read_strings(ds, false, type, space, n, name);
  else
    malformed(ds, "a column must hold floats, integers or strings");
  return Column(name, attr_string(ds, "unit"), std::move(data));
}

Datum read_datum(hid_t parent, const std::string& name) {
  Object obj(H5Oopen(parent, name.c_str(), H5P_DEFAULT), "cannot open", parent, name);
  H5I_type_t type = H5Iget_type(obj);
  std::string kind = attr_string(obj, "kind");
  if (type == H5I_DATASET && kind == "scalar") {
    Space space(H5Dget_space(obj), "cannot read dataspace of", obj);
    Type t(H5Dget_type(obj), "cannot read type of", obj);
    if (H5Sget_simple_extent_type(space) != H5S_SCALAR || H5Tget_class(t) != H5T_FLOAT)
      malformed(obj, "a scalar must be a 0-d float dataset");
    Scalar s;
    ok(H5Dread(obj, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &s.value), "cannot read",
       obj);
    s.unit = attr_string(obj, "unit");
    return s;
  }
  if (type != H5I_GROUP || kind != "table")
    malformed(obj, "expected a table group or a scalar dataset, found kind '" + kind + "'");
  Table table;
  std::string columns = attr_string(obj, "columns");
  for (std::size_t start = 0; !columns.empty() && start <= columns.size();) {
    std::size_t end = std::min(columns.find('\n', start), columns.size());
    table.add(read_column(obj, columns.substr(start, end - start)));
    start = end + 1;
  }
  for (const auto& attr : attr_names(obj))
    if (attr.starts_with("meta:")) table.meta[attr.substr(5)] = attr_string(obj, attr.c_str());
  return table;
}

// The names of a group's links, in HDF5's name order.
std::vector<std::string> child_names(hid_t group) {
  H5G_info_t info;
  ok(H5Gget_info(group, &info), "cannot list", group);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    auto name_at = [&](char* buf, std::size_t size) {
      return H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, size, H5P_DEFAULT);
    };
    ssize_t len = name_at(nullptr, 0);
    if (len < 0) fail("cannot list", group);
    std::string name(len + 1, '\0');
    if (name_at(name.data(), name.size()) < 0) fail("cannot list", group);
    name.resize(len);
    names.push_back(std::move(name));
  }
  return names;
}

DatumMap read_children(hid_t group) {
  DatumMap out;
  for (const std::string& name : child_names(group)) out.emplace(name, read_datum(group, name));
  return out;
}

File open_read(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Error("no such file");
  return File(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open file");
}

// A results file is checked against its checksum before HDF5 parses it (seal.hpp).
File open_results(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Error("no such file");
  verify_sealed(file);
  return open_read(file);
}

// A provenance column in its stored type: uint64 stays unsigned (seeds), the rest as in a table.
// Its unit as written: "" for text (a Column would make it "1").
ProvColumn read_prov_column(hid_t table, const std::string& name) {
  std::string unit;
  {
    Dataset ds(H5Dopen2(table, name.c_str(), H5P_DEFAULT), "cannot open column", table, name);
    Type type(H5Dget_type(ds), "cannot read type of", ds);
    unit = attr_string(ds, "unit");
    if (H5Tget_class(type) == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_NONE) {
      Space space(H5Dget_space(ds), "cannot read dataspace of", ds);
      std::vector<std::uint64_t> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
      if (!v.empty())
        ok(H5Dread(ds, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "cannot read",
           ds);
      return {name, unit, std::move(v)};
    }
  }
  Column c = read_column(table, name);
  ProvColumn out{name, unit, {}};
  std::visit([&](auto& v) { out.data = std::move(v); }, c.data());
  return out;
}

// One attribute of /provenance: a string, a signed or unsigned integer, or a real.
Provenance::Attr read_attr(hid_t obj, const std::string& name) {
  Attr a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "cannot open attribute", obj, name);
  Type t(H5Aget_type(a), "cannot read type of attribute", obj, name);
  const H5T_class_t cls = H5Tget_class(t);
  if (cls == H5T_STRING) return attr_string(obj, name.c_str());
  auto number = [&](auto v, hid_t mem) -> Provenance::Attr {
    ok(H5Aread(a, mem, &v), "cannot read attribute", obj, name);
    return v;
  };
  if (cls == H5T_INTEGER && H5Tget_sign(t) == H5T_SGN_NONE)
    return number(std::uint64_t{}, H5T_NATIVE_UINT64);
  if (cls == H5T_INTEGER) return number(std::int64_t{}, H5T_NATIVE_INT64);
  if (cls == H5T_FLOAT) return number(double{}, H5T_NATIVE_DOUBLE);
  malformed(obj, "attribute '" + name + "' is neither a string nor a number");
}

// The results format of an open file: 1 when it has no format attribute (maic before
// 2026-12-21).
std::int64_t results_format(hid_t f) {
  const htri_t has = H5Aexists(f, kFormatAttr);
  if (has < 0) fail("cannot read the attributes of the file");
  if (has == 0) return 1;
  const Provenance::Attr attr = read_attr(f, kFormatAttr);
  const auto* v = std::get_if<std::int64_t>(&attr);
  if (!v) malformed(f, std::string("attribute '") + kFormatAttr + "' is not an integer");
  return *v;
}

// Format 1: /nodes/<node>/<port> holds every output, a scalar as a 0-d dataset.
std::map<std::string, DatumMap> read_outputs_format1(hid_t f, const std::string* wanted) {
  Group g(H5Gopen2(f, "/nodes", H5P_DEFAULT), "no group '/nodes'");
  std::map<std::string, DatumMap> out;
  for (const std::string& name : child_names(g)) {
    if (wanted && name != *wanted) continue;
    Group node(H5Gopen2(g, name.c_str(), H5P_DEFAULT), "cannot open", g, name);
    out.emplace(name, read_children(node));
  }
  return out;
}

// One text column of /outputs, checked to have `rows` rows.
const std::vector<std::string>& text_column(const ProvColumn& c, hid_t table, std::size_t rows) {
  const auto* v = std::get_if<std::vector<std::string>>(&c.data);
  if (!v || v->size() != rows)
    malformed(table, "column '" + c.name + "' must be text with one row per output");
  return *v;
}

// Format 2: the rows of /outputs (see outputs_table), tables read from /nodes/<node>/<port>.
std::map<std::string, DatumMap> read_outputs_format2(hid_t f, const std::string* wanted) {
  Group index(H5Gopen2(f, "/outputs", H5P_DEFAULT), "no table '/outputs'");
  const ProvColumn node_col = read_prov_column(index, "node");
  const ProvColumn value_col = read_prov_column(index, "value");
  const auto* node = std::get_if<std::vector<std::string>>(&node_col.data);
  const auto* value = std::get_if<std::vector<double>>(&value_col.data);
  if (!node) malformed(index, "column 'node' must be text");
  const std::size_t rows = node->size();
  if (!value || value->size() != rows)
    malformed(index, "column 'value' must be float64 with one row per output");
  const ProvColumn port_col = read_prov_column(index, "port");
  const ProvColumn kind_col = read_prov_column(index, "kind");
  const ProvColumn unit_col = read_prov_column(index, "unit");
  const auto& port = text_column(port_col, index, rows);
  const auto& kind = text_column(kind_col, index, rows);
  const auto& unit = text_column(unit_col, index, rows);
  std::map<std::string, DatumMap> out;
  std::optional<Group> tables;
  for (std::size_t i = 0; i < rows; ++i) {
    if (wanted && (*node)[i] != *wanted) continue;
    DatumMap& datums = out[(*node)[i]];
    if (kind[i] == kScalarRow) {
      datums.emplace(port[i], Scalar{(*value)[i], unit[i]});
    } else if (kind[i] == kTableRow) {
      if (!tables) tables.emplace(H5Gopen2(f, "/nodes", H5P_DEFAULT), "no group '/nodes'");
      Group g(H5Gopen2(*tables, (*node)[i].c_str(), H5P_DEFAULT), "cannot open", *tables,
              (*node)[i]);
      datums.emplace(port[i], read_datum(g, port[i]));
    } else if (kind[i] != kNoOutputsRow) {
      malformed(index, "row " + std::to_string(i) + " has kind '" + kind[i] +
                           "' (expected scalar, table or none)");
    }
  }
  return out;
}

// Every output of the file (of node `wanted` only, when given), in either format.
std::map<std::string, DatumMap> read_outputs(hid_t f, const std::string* wanted) {
  const std::int64_t format = results_format(f);
  if (format == 1) return read_outputs_format1(f, wanted);
  if (format == kResultsFormat) return read_outputs_format2(f, wanted);
  throw Error("results format " + std::to_string(format) + ": this maic reads formats 1 and " +
              std::to_string(kResultsFormat) + " (a newer maic wrote the file)");
}

}  // namespace

void write_results(const fs::path& file, const std::map<std::string, DatumMap>& outputs,
                   const RunRecord& run, const std::function<void()>& before_provenance) {
  Session session;
  write_atomically(file, "results file", true, [&](Writer& w, hid_t f) {
    w.attr_num(f, kFormatAttr, kResultsFormat);
    write_prov_table(w, f, outputs_table(outputs));
    write_output_tables(w, f, outputs);
    if (before_provenance) before_provenance();
    Group prov = w.group(f, "provenance");
    w.strings(prov, "workflow", &run.workflow_text, std::nullopt);
    w.attr(prov, "workflow_path", run.workflow_path);
    w.attr(prov, "workflow_name", run.workflow_name);
    w.attr(prov, "core_version", run.core_version);
    w.attr(prov, "git_commit", run.git_commit);
    w.attr(prov, "host", run.host);
    w.attr(prov, "start_time", run.start_time);
    w.attr(prov, "end_time", run.end_time);
    w.attr(prov, "command_line", run.command_line);
    w.attr(prov, "status", run.status);
    w.attr_num(prov, "seed", run.seed);
    w.attr_num(prov, "jobs", std::int64_t{run.jobs});
    w.attr_num(prov, "threads", std::int64_t{run.threads});
    if (!run.mpi_layout.empty()) w.attr(prov, "mpi", run.mpi_layout);
    for (const ProvTable& t : provenance_tables(run.nodes, !run.mpi_layout.empty()))
      write_prov_table(w, prov, t);
  });
}

void write_entry(const fs::path& file, const DatumMap& outputs, const std::string& key) {
  Session session;
  write_atomically(file, "cache entry", false, [&](Writer& w, hid_t f) {
    w.attr(f, "key", key, true);
    for (const auto& [port, datum] : outputs) write_datum(w, f, port, datum);
  });
}

DatumMap read_entry(const fs::path& file, const std::string& key) {
  Session session;
  try {
    File f = open_read(file);
    std::string stored = attr_string(f, "key");
    if (stored != key) throw Error("its key is '" + stored + "', expected '" + key + "'");
    return read_children(f);
  } catch (const std::exception& e) {
    throw Error("cannot read cache entry '" + file.string() + "': " + e.what());
  }
}

std::map<std::string, DatumMap> read_nodes(const fs::path& results) {
  Session session;
  try {
    File f = open_results(results);
    return read_outputs(f, nullptr);
  } catch (const std::exception& e) {
    throw Error("cannot read '" + results.string() + "': " + e.what());
  }
}

DatumMap read_node(const fs::path& results, const std::string& node) {
  Session session;
  try {
    File f = open_results(results);
    auto outputs = read_outputs(f, &checked_name(node, "node"));
    if (outputs.empty())
      throw Error("the file has no outputs of node '" + node +
                  "' (it did not finish, or is not a node of this run)");
    return std::move(outputs.begin()->second);
  } catch (const std::exception& e) {
    throw Error("cannot read node '" + node + "' from '" + results.string() + "': " + e.what());
  }
}

}  // namespace maic::h5

namespace maic::h5 {

Provenance read_provenance(const fs::path& results) {
  Session session;
  try {
    File f = open_results(results);
    Group prov(H5Gopen2(f, "/provenance", H5P_DEFAULT), "no group '/provenance'");
    Provenance out;
    for (const std::string& name : attr_names(prov)) out.attrs.emplace(name, read_attr(prov, name));
    for (const std::string& name : child_names(prov)) {
      if (name == "workflow") {
        Dataset ds(H5Dopen2(prov, "workflow", H5P_DEFAULT), "cannot open", prov, name);
        Type type(H5Dget_type(ds), "cannot read type of", ds);
        Space space(H5Dget_space(ds), "cannot read dataspace of", ds);
        out.workflow = read_strings(ds, false, type, space, 1, name).front();
        continue;
      }
      Group g(H5Gopen2(prov, name.c_str(), H5P_DEFAULT), "cannot open", prov, name);
      ProvTable& t = out.tables.emplace_back(ProvTable{name, {}});
      const std::string columns = attr_string(g, "columns");
      for (std::size_t start = 0; !columns.empty() && start <= columns.size();) {
        const std::size_t end = std::min(columns.find('\n', start), columns.size());
        t.columns.push_back(read_prov_column(g, columns.substr(start, end - start)));
        start = end + 1;
      }
    }
    return out;
  } catch (const std::exception& e) {
    throw Error("cannot read the provenance of '" + results.string() + "': " + e.what());
  }
}

}  // namespace maic::h5
