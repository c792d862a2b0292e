// Tests of the HDF5 layout of results files and cache entries. Layout checks read the files with
// the HDF5 C API directly, as an outside tool (h5py, h5dump) would.
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hdf5_store.hpp"
#include "maic/errors.hpp"
#include "provenance_rows.hpp"
#include "seal.hpp"

namespace fs = std::filesystem;
namespace test = maic::test;
using maic::Datum;
using maic::Scalar;
using maic::Table;
using maic::Value;
namespace h5 = maic::h5;

namespace {

class Hdf5Store : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("maic_hdf5_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    // Every handle the store opened has been closed again.
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t bits(double d) {
  return std::bit_cast<std::uint64_t>(d);
}

const std::vector<double>& special_doubles() {
  static const std::vector<double> v = {
      0.0,
      -0.0,
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(),
      -std::numeric_limits<double>::quiet_NaN(),
      std::bit_cast<double>(std::uint64_t{0x7ff4000000000abcULL}),  // NaN with a payload
      std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::lowest(),
      0.1,
  };
  return v;
}

Table sample_table() {
  Table t;
  t.add("x", "m", special_doubles());
  std::vector<std::int64_t> n(special_doubles().size(), 42);
  n[0] = std::numeric_limits<std::int64_t>::min();
  n[1] = std::numeric_limits<std::int64_t>::max();
  n[2] = 0;
  n[3] = -1;
  t.add("n", "1", n);
  std::vector<std::string> s(special_doubles().size(), "plain");
  s[0] = "";
  s[1] = "Ærøskøbing µm ∂ 粒子 🙂";
  s[2] = "two\nlines\tand \"quotes\"";
  t.add("label", s);
  t.add(maic::Column("velocity µ", "m s^-1", std::vector<double>(s.size(), 1.5)));
  t.meta["stiffness"] = "1e6 N m^-1";
  t.meta["empty"] = "";
  t.meta["ünïcode key"] = "värde";
  return t;
}

// Tables compare with ==, but NaN != NaN, so float columns are compared bit by bit.
void expect_same(const Datum& want, const Datum& got) {
  ASSERT_EQ(want.index(), got.index());
  if (const auto* s = std::get_if<Scalar>(&want)) {
    EXPECT_EQ(bits(s->value), bits(std::get<Scalar>(got).value));
    EXPECT_EQ(s->unit, std::get<Scalar>(got).unit);
    return;
  }
  const auto& a = std::get<Table>(want);
  const auto& b = std::get<Table>(got);
  EXPECT_EQ(a.meta, b.meta);
  ASSERT_EQ(a.num_columns(), b.num_columns());
  for (std::size_t i = 0; i < a.num_columns(); ++i) {
    const auto& ca = a.columns()[i];
    const auto& cb = b.columns()[i];
    EXPECT_EQ(ca.name(), cb.name());
    EXPECT_EQ(ca.unit(), cb.unit()) << ca.name();
    ASSERT_EQ(ca.type(), cb.type()) << ca.name();
    if (ca.type() != maic::ColumnType::Float64) {
      EXPECT_EQ(ca.data(), cb.data()) << ca.name();
      continue;
    }
    const auto& va = std::get<std::vector<double>>(ca.data());
    const auto& vb = std::get<std::vector<double>>(cb.data());
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t r = 0; r < va.size(); ++r) EXPECT_EQ(bits(va[r]), bits(vb[r])) << r;
  }
}

h5::RunRecord sample_run() {
  h5::RunRecord run;
  run.workflow_text = "name: demo\nnodes:\n  dem: {component: dem, seed: 7}  # µ\n\n";
  run.workflow_path = "/tmp/demo.yaml";
  run.workflow_name = "demo";
  run.core_version = "0.1.0";
  run.host = "node-1";
  run.start_time = "2024-01-01T00:00:00Z";
  run.end_time = "2024-01-01T00:01:00Z";
  run.command_line = "maic run demo.yaml";
  run.status = "ok";
  run.seed = std::numeric_limits<std::uint64_t>::max();
  run.jobs = 4;
  run.threads = 2;
  h5::NodeRecord n;
  n.node = "dem";
  n.component = "dem";
  n.component_version = "1.2";
  n.library_path = "/usr/lib/maic/plugins/libdem.so";
  n.library_version = "1.2.0";
  n.library_hash = "abc123";
  n.status = "ran";
  n.warnings = {"first", "second ⚠"};
  n.runs = {{0, 1, "k1", -1}, {1, std::numeric_limits<std::uint64_t>::max(), "k2", -1}};
  n.instances = 2;
  n.wall_seconds = 1.25;
  n.params = {{"radius", Value(0.001)},
              {"steps", Value(std::int64_t{100})},
              {"verbose", Value(true)},
              {"material", Value("steel")},
              {"species", Value(Value::List{Value("a"), Value(1)})}};
  n.param_units = {{"radius", "m"}, {"speed", "m s^-1"}};
  n.sweep = {{"speed", Value(Value::List{Value(1.0), Value(2)})},
             {"mode", Value(Value::List{Value("x"), Value("y")})},
             {"count", Value(Value::List{Value(1), Value(2), Value(3)})}};
  h5::NodeRecord skipped;
  skipped.node = "empty";
  skipped.status = "skipped";
  run.nodes = {n, skipped};
  return run;
}

std::map<std::string, h5::DatumMap> sample_outputs() {
  return {{"dem", {{"particles", sample_table()}, {"energy", Scalar{-0.0, "J"}}}}, {"empty", {}}};
}

// ---- raw HDF5 helpers for layout checks

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
  operator hid_t() const { return id; }
};

// Reads a string attribute, checking it is what h5py reads as str: variable-length UTF-8.
std::string raw_attr(hid_t obj, const char* name) {
  Id a{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  if (a < 0) return "<missing " + std::string(name) + ">";
  Id t{H5Aget_type(a), H5Tclose};
  EXPECT_EQ(H5Tget_class(t), H5T_STRING) << name;
  EXPECT_GT(H5Tis_variable_str(t), 0) << name;
  EXPECT_EQ(H5Tget_cset(t), H5T_CSET_UTF8) << name;
  char* s = nullptr;
  EXPECT_GE(H5Aread(a, t, &s), 0);
  std::string out = s ? s : "";
  H5free_memory(s);
  return out;
}

bool raw_type_is(hid_t obj, hid_t want, bool attribute = false, const char* name = nullptr) {
  Id x = attribute ? Id{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose} : Id{-1, H5Aclose};
  Id t{attribute ? H5Aget_type(x) : H5Dget_type(obj), H5Tclose};
  return H5Tequal(t, want) > 0;
}

hssize_t raw_rank(hid_t ds) {
  Id s{H5Dget_space(ds), H5Sclose};
  return H5Sget_simple_extent_ndims(s);
}

// Writes sample_outputs() with sample_run() to dir/results.h5, the file the layout checks read.
fs::path write_sample_results(const fs::path& dir) {
  fs::path file = dir / "results.h5";
  h5::write_results(file, sample_outputs(), sample_run());
  return file;
}

}  // namespace

TEST_F(Hdf5Store, EntryRoundTripsEveryColumnTypeMetaAndScalars) {
  h5::DatumMap out = {{"table", sample_table()},
                      {"scalar", Scalar{3.5, "kg m^-3"}},
                      {"dimensionless", Scalar{}},
                      {"port ü", Scalar{-1e-300, "s"}}};
  for (double d : special_doubles()) out["s" + std::to_string(out.size())] = Scalar{d, "Pa"};
  fs::path file = dir_ / "entry.h5";
  h5::write_entry(file, out, "key-1");
  h5::DatumMap back = h5::read_entry(file, "key-1");
  ASSERT_EQ(back.size(), out.size());
  for (const auto& [port, datum] : out) {
    ASSERT_TRUE(back.count(port)) << port;
    SCOPED_TRACE(port);
    expect_same(datum, back.at(port));
  }
  EXPECT_EQ(files(), std::vector<std::string>{"entry.h5"});
}

TEST_F(Hdf5Store, EmptyTablesRoundTrip) {
  Table zero_rows;
  zero_rows.add("x", "m", std::vector<double>{});
  zero_rows.add("n", "1", std::vector<std::int64_t>{});
  zero_rows.add("s", std::vector<std::string>{});
  Table zero_columns;
  zero_columns.meta["note"] = "nothing here";
  h5::DatumMap out = {{"rows", zero_rows}, {"columns", zero_columns}, {"bare", Table{}}};
  fs::path file = dir_ / "empty.h5";
  h5::write_entry(file, out, "k");
  h5::write_entry(dir_ / "nothing.h5", {}, "k");
  EXPECT_TRUE(h5::read_entry(dir_ / "nothing.h5", "k").empty());
  h5::DatumMap back = h5::read_entry(file, "k");
  ASSERT_EQ(back.size(), 3u);
  for (const auto& [port, datum] : out) expect_same(datum, back.at(port));
  EXPECT_EQ(std::get<Table>(back.at("rows")).rows(), 0u);
  EXPECT_EQ(std::get<Table>(back.at("columns")).num_columns(), 0u);
}

// The layout of results.h5, read with the HDF5 C API as an outside tool (h5py, h5dump) would:
// here the outputs, a table as a group of 1-d column datasets, a scalar as a row of /outputs.
TEST_F(Hdf5Store, ResultsLayoutOfTablesAndScalars) {
  fs::path file = write_sample_results(dir_);
  EXPECT_EQ(files(), std::vector<std::string>{"results.h5"});

  Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(f, 0);
  Id t{H5Gopen2(f, "/nodes/dem/particles", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(t, 0);
  EXPECT_EQ(raw_attr(t, "kind"), "table");
  EXPECT_EQ(raw_attr(t, "columns"), "x\nn\nlabel\nvelocity µ");
  EXPECT_EQ(raw_attr(t, "meta:stiffness"), "1e6 N m^-1");
  EXPECT_EQ(raw_attr(t, "meta:ünïcode key"), "värde");
  H5G_info_t info;
  ASSERT_GE(H5Gget_info(t, &info), 0);
  EXPECT_EQ(info.nlinks, 4u);
  for (const char* col : {"x", "n", "label", "velocity µ"}) {
    Id ds{H5Dopen2(t, col, H5P_DEFAULT), H5Dclose};
    ASSERT_GE(ds, 0) << col;
    EXPECT_GT(H5Aexists(ds, "unit"), 0) << col;
    EXPECT_EQ(raw_rank(ds), 1) << col;
  }
  Id x{H5Dopen2(t, "x", H5P_DEFAULT), H5Dclose};
  EXPECT_TRUE(raw_type_is(x, H5T_IEEE_F64LE));
  EXPECT_EQ(raw_attr(x, "unit"), "m");
  Id plist{H5Dget_create_plist(x), H5Pclose};
  EXPECT_EQ(H5Pget_layout(plist), H5D_CONTIGUOUS);
  Id n{H5Dopen2(t, "n", H5P_DEFAULT), H5Dclose};
  EXPECT_TRUE(raw_type_is(n, H5T_STD_I64LE));
  Id label{H5Dopen2(t, "label", H5P_DEFAULT), H5Dclose};
  Id lt{H5Dget_type(label), H5Tclose};
  EXPECT_GT(H5Tis_variable_str(lt), 0);
  EXPECT_EQ(H5Tget_cset(lt), H5T_CSET_UTF8);
  EXPECT_EQ(raw_attr(label, "unit"), "1");

  // Only tables have groups under /nodes: the scalar is a row of /outputs, and a node without
  // outputs has no group but a row of kind "none".
  EXPECT_EQ(H5Lexists(f, "/nodes/dem/energy", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(f, "/nodes/empty", H5P_DEFAULT), 0);
}

// The index /outputs of results format 2: one row per output, a scalar's value and unit in its
// row, a table's at /nodes/<node>/<port>; the format in an int64 attribute of the root.
TEST_F(Hdf5Store, ResultsLayoutOfTheOutputsIndex) {
  fs::path file = write_sample_results(dir_);
  Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(f, 0);
  EXPECT_TRUE(raw_type_is(f, H5T_STD_I64LE, true, "maic_results_format"));
  std::int64_t format = 0;
  Id a{H5Aopen(f, "maic_results_format", H5P_DEFAULT), H5Aclose};
  ASSERT_GE(H5Aread(a, H5T_NATIVE_INT64, &format), 0);
  EXPECT_EQ(format, 2);

  Id index{H5Gopen2(f, "/outputs", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(index, 0);
  EXPECT_EQ(raw_attr(index, "kind"), "table");
  EXPECT_EQ(raw_attr(index, "columns"), "node\nport\nkind\nvalue\nunit");
  Id value{H5Dopen2(index, "value", H5P_DEFAULT), H5Dclose};
  EXPECT_TRUE(raw_type_is(value, H5T_IEEE_F64LE));
  std::vector<double> values(3);
  ASSERT_GE(H5Dread(value, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  EXPECT_EQ(bits(values[0]), bits(-0.0));                       // dem.energy, its sign kept
  EXPECT_TRUE(std::isnan(values[1]) && std::isnan(values[2]));  // a table, a node without any

  const auto rows = test::table_rows(file, "/outputs");
  ASSERT_EQ(rows.size(), 3u);
  auto cells = [](const test::ProvRow& r) {
    return std::vector<std::string>{r.at("node"), r.at("port"), r.at("kind"), r.at("unit")};
  };
  EXPECT_EQ(cells(rows[0]), (std::vector<std::string>{"dem", "energy", "scalar", "J"}));
  EXPECT_EQ(cells(rows[1]), (std::vector<std::string>{"dem", "particles", "table", ""}));
  EXPECT_EQ(cells(rows[2]), (std::vector<std::string>{"empty", "", "none", ""}));
}

// Writes a results file of format 1 (maic before 2026-12-21) by hand, as its documentation
// describes it: every output under /nodes/<node>/<port>, a scalar a 0-d float64 dataset with
// attributes kind and unit, a table a group; sealed as maic sealed it.
namespace {
void write_format1_results(const fs::path& file) {
  Id fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
  ASSERT_GE(H5Pset_userblock(fcpl, maic::h5::kSealBlock), 0);
  {
    Id f{H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose};
    Id nodes{H5Gcreate2(f, "/nodes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    Id dem{H5Gcreate2(nodes, "dem", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    Id empty{H5Gcreate2(nodes, "empty", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    Id str{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(str, H5T_VARIABLE);
    H5Tset_cset(str, H5T_CSET_UTF8);
    Id scalar{H5Screate(H5S_SCALAR), H5Sclose};
    auto text_attr = [&](hid_t obj, const char* name, const char* value) {
      Id at{H5Acreate2(obj, name, str, scalar, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
      H5Awrite(at, str, &value);
    };
    const double energy = 2.5;
    Id e{H5Dcreate2(dem, "energy", H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
         H5Dclose};
    H5Dwrite(e, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &energy);
    text_attr(e, "kind", "scalar");
    text_attr(e, "unit", "J");
    Id t{H5Gcreate2(dem, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    text_attr(t, "kind", "table");
    text_attr(t, "columns", "x");
    const hsize_t n = 2;
    const double x[2] = {0.5, 1.5};
    Id space{H5Screate_simple(1, &n, nullptr), H5Sclose};
    Id xs{H5Dcreate2(t, "x", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
          H5Dclose};
    H5Dwrite(xs, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x);
    text_attr(xs, "unit", "m");
  }
  h5::reseal_file(file);
}
}  // namespace

// A file of format 1 is still read; one of a format this maic does not know is refused, naming
// the format.
TEST_F(Hdf5Store, ResultsOfFormat1AreReadAndUnknownFormatsRefused) {
  const fs::path old = dir_ / "old.h5";
  write_format1_results(old);
  const auto nodes = h5::read_nodes(old);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_TRUE(nodes.at("empty").empty());
  expect_same(Scalar{2.5, "J"}, nodes.at("dem").at("energy"));
  EXPECT_EQ(std::get<Table>(h5::read_node(old, "dem").at("particles")).f64("x"),
            (std::vector<double>{0.5, 1.5}));
  EXPECT_THROW(h5::read_node(old, "nope"), maic::Error);

  const fs::path future = write_sample_results(dir_);
  {
    Id f{H5Fopen(future.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    Id a{H5Aopen(f, "maic_results_format", H5P_DEFAULT), H5Aclose};
    const std::int64_t three = 3;
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &three), 0);
  }
  h5::reseal_file(future);
  for (auto read : {+[](const fs::path& p) { h5::read_nodes(p); },
                    +[](const fs::path& p) { h5::read_node(p, "dem"); }}) {
    try {
      read(future);
      ADD_FAILURE() << "a file of format 3 was read";
    } catch (const maic::Error& e) {
      EXPECT_NE(std::string(e.what()).find("results format 3: this maic reads formats 1 and 2"),
                std::string::npos)
          << e.what();
    }
  }
}

// The run's provenance: its string attributes, the unsigned seed, the verbatim workflow.
TEST_F(Hdf5Store, ResultsLayoutOfRunProvenance) {
  const h5::RunRecord run = sample_run();
  fs::path file = write_sample_results(dir_);
  Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(f, 0);
  Id p{H5Gopen2(f, "/provenance", H5P_DEFAULT), H5Gclose};
  ASSERT_GE(p, 0);
  EXPECT_EQ(raw_attr(p, "workflow_path"), run.workflow_path);
  EXPECT_EQ(raw_attr(p, "workflow_name"), run.workflow_name);
  EXPECT_EQ(raw_attr(p, "core_version"), run.core_version);
  EXPECT_EQ(raw_attr(p, "git_commit"), "");
  EXPECT_EQ(raw_attr(p, "host"), run.host);
  EXPECT_EQ(raw_attr(p, "start_time"), run.start_time);
  EXPECT_EQ(raw_attr(p, "end_time"), run.end_time);
  EXPECT_EQ(raw_attr(p, "command_line"), run.command_line);
  EXPECT_EQ(raw_attr(p, "status"), "ok");
  EXPECT_TRUE(raw_type_is(p, H5T_STD_U64LE, true, "seed"));
  std::uint64_t seed = 0;
  std::int64_t jobs = 0, threads = 0;
  Id sa{H5Aopen(p, "seed", H5P_DEFAULT), H5Aclose};
  Id ja{H5Aopen(p, "jobs", H5P_DEFAULT), H5Aclose};
  Id ta{H5Aopen(p, "threads", H5P_DEFAULT), H5Aclose};
  ASSERT_GE(H5Aread(sa, H5T_NATIVE_UINT64, &seed), 0);
  ASSERT_GE(H5Aread(ja, H5T_NATIVE_INT64, &jobs), 0);
  ASSERT_GE(H5Aread(ta, H5T_NATIVE_INT64, &threads), 0);
  EXPECT_EQ(seed, run.seed);
  EXPECT_EQ(jobs, 4);
  EXPECT_EQ(threads, 2);

  Id wf{H5Dopen2(p, "workflow", H5P_DEFAULT), H5Dclose};
  ASSERT_GE(wf, 0);
  EXPECT_EQ(raw_rank(wf), 0);
  Id wt{H5Dget_type(wf), H5Tclose};
  EXPECT_EQ(H5Tget_cset(wt), H5T_CSET_UTF8);
  char* text = nullptr;
  ASSERT_GE(H5Dread(wf, wt, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), 0);
  EXPECT_EQ(std::string(text), run.workflow_text);
  H5free_memory(text);
}

// The nodes' provenance: one row per node in /provenance/nodes, with the column types h5py
// reads as str, int64 and float64; one row per instance with its unsigned seed and cache key.
TEST_F(Hdf5Store, ResultsLayoutOfNodeProvenance) {
  fs::path file = write_sample_results(dir_);
  const auto nodes = test::provenance_rows(file, "nodes");
  ASSERT_EQ(nodes.size(), 2u);
  const test::ProvRow dem = nodes[0];
  EXPECT_EQ(dem.at("node"), "dem");
  EXPECT_EQ(dem.at("component"), "dem");
  EXPECT_EQ(dem.at("component_version"), "1.2");
  EXPECT_EQ(dem.at("library_path"), "/usr/lib/maic/plugins/libdem.so");
  EXPECT_EQ(dem.at("library_version"), "1.2.0");
  EXPECT_EQ(dem.at("library_hash"), "abc123");
  EXPECT_EQ(dem.at("status"), "ran");
  EXPECT_EQ(dem.at("error"), "");
  EXPECT_EQ(dem.at("instances"), "2");
  EXPECT_EQ(dem.at("wall_seconds"), "1.25");
  EXPECT_EQ(nodes[1].at("node"), "empty");
  EXPECT_EQ(nodes[1].at("status"), "skipped");
  Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(f, 0);
  Id g{H5Gopen2(f, "/provenance/nodes", H5P_DEFAULT), H5Gclose};
  EXPECT_EQ(raw_attr(g, "kind"), "table");
  for (auto [column, type] :
       {std::pair{"instances", H5T_STD_I64LE}, std::pair{"threads", H5T_STD_I64LE},
        std::pair{"wall_seconds", H5T_IEEE_F64LE}}) {
    Id d{H5Dopen2(g, column, H5P_DEFAULT), H5Dclose};
    EXPECT_TRUE(raw_type_is(d, type)) << column;
    EXPECT_EQ(raw_rank(d), 1) << column;
  }
  Id wall{H5Dopen2(g, "wall_seconds", H5P_DEFAULT), H5Dclose};
  EXPECT_EQ(raw_attr(wall, "unit"), "s");
  Id seed{H5Dopen2(f, "/provenance/instances/seed", H5P_DEFAULT), H5Dclose};
  EXPECT_TRUE(raw_type_is(seed, H5T_STD_U64LE));
  const auto instances = test::provenance_rows(file, "instances");
  ASSERT_EQ(instances.size(), 2u);  // the skipped node ran none
  EXPECT_EQ(
      instances[0],
      (test::ProvRow{{"node", "dem"}, {"instance", "0"}, {"seed", "1"}, {"cache_key", "k1"}}));
  EXPECT_EQ(instances[1].at("seed"), "18446744073709551615");
  EXPECT_EQ(instances[1].at("cache_key"), "k2");
  EXPECT_EQ(instances[1].count("mpi_rank"), 0u);  // serial runs have no rank column
  const auto warnings = test::provenance_rows(file, "warnings");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[1], (test::ProvRow{{"node", "dem"}, {"message", "second ⚠"}}));
}

// A node's parameters and sweep values, one row each: the text, the number in SI with its unit,
// the type.
TEST_F(Hdf5Store, ResultsLayoutOfNodeParamsAndSweep) {
  fs::path file = write_sample_results(dir_);
  const auto params = test::provenance_rows(file, "params");
  ASSERT_EQ(params.size(), 5u);
  auto param = [&](const std::string& name) {
    return test::row_where(params, {{"node", "dem"}, {"name", name}}).value_or(test::ProvRow{});
  };
  EXPECT_EQ(param("radius"), (test::ProvRow{{"node", "dem"},
                                            {"name", "radius"},
                                            {"value", "0.001"},
                                            {"value_si", "0.001"},
                                            {"unit", "m"},
                                            {"type", "real"},
                                            {"from", ""}}));
  EXPECT_EQ(param("steps").at("type"), "int");
  EXPECT_EQ(param("steps").at("value_si"), "100");
  EXPECT_EQ(param("verbose").at("type"), "bool");
  EXPECT_EQ(param("verbose").at("value"), "true");
  EXPECT_EQ(param("verbose").at("value_si"), "1");
  EXPECT_EQ(param("species").at("value"), Value(Value::List{Value("a"), Value(1)}).canonical());
  EXPECT_EQ(param("species").at("type"), "canonical");
  EXPECT_EQ(param("species").at("value_si"), "nan");
  EXPECT_EQ(param("material").at("type"), "string");
  EXPECT_EQ(param("material").at("value"), "steel");

  const auto sweep = test::provenance_rows(file, "sweep");
  ASSERT_EQ(sweep.size(), 7u);  // speed 2, mode 2, count 3
  auto point = [&](const std::string& name, int i) {
    return test::row_where(sweep, {{"name", name}, {"instance", std::to_string(i)}})
        .value_or(test::ProvRow{});
  };
  EXPECT_EQ(point("speed", 1).at("value_si"), "2");  // an integer of a real parameter is a real
  EXPECT_EQ(point("speed", 1).at("type"), "real");
  EXPECT_EQ(point("speed", 0).at("unit"), "m s^-1");
  EXPECT_EQ(point("count", 2).at("value"), "3");
  EXPECT_EQ(point("count", 2).at("type"), "int");
  EXPECT_EQ(point("mode", 1).at("value"), "y");
  EXPECT_EQ(point("mode", 1).at("type"), "string");
}

// The provenance is a fixed set of tables: its HDF5 objects do not grow with the nodes (a group
// of attributes and datasets per node was most of a node's cost, docs/performance.md).
TEST_F(Hdf5Store, ProvenanceObjectsDoNotGrowWithTheNodes) {
  auto objects_under_provenance = [&](int nodes) {
    h5::RunRecord run = sample_run();
    run.nodes.resize(1);
    for (int i = 1; i < nodes; ++i) {
      run.nodes.push_back(run.nodes.front());
      run.nodes.back().node = "n" + std::to_string(i);
    }
    const fs::path file = dir_ / ("p" + std::to_string(nodes) + ".h5");
    h5::write_results(file, {}, run);
    Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    hsize_t count = 0;  // every link under /provenance, at any depth
    auto visit = [](hid_t, const char*, const H5L_info_t*, void* n) -> herr_t {
      ++*static_cast<hsize_t*>(n);
      return 0;
    };
    EXPECT_GE(H5Lvisit_by_name(f, "/provenance", H5_INDEX_NAME, H5_ITER_NATIVE, visit, &count,
                               H5P_DEFAULT),
              0);
    EXPECT_EQ(test::provenance_rows(file, "nodes").size(), static_cast<std::size_t>(nodes));
    return count;
  };
  EXPECT_EQ(objects_under_provenance(2), objects_under_provenance(50));
}

// What write_results wrote reads back node by node, bit for bit.
TEST_F(Hdf5Store, ResultsReadBackPerNode) {
  fs::path file = write_sample_results(dir_);
  h5::DatumMap dem = h5::read_node(file, "dem");
  ASSERT_EQ(dem.size(), 2u);
  expect_same(sample_table(), dem.at("particles"));
  expect_same(Scalar{-0.0, "J"}, dem.at("energy"));
  EXPECT_TRUE(h5::read_node(file, "empty").empty());
  EXPECT_THROW(h5::read_node(file, "nope"), maic::Error);
}

TEST_F(Hdf5Store, IdenticalDataGivesIdenticalFiles) {
  h5::write_results(dir_ / "a.h5", sample_outputs(), sample_run());
  h5::write_entry(dir_ / "scratch.h5", {{"t", sample_table()}}, "noise in between");
  // Object timestamps have one-second resolution: a later second must not change the bytes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  h5::write_results(dir_ / "b.h5", sample_outputs(), sample_run());
  EXPECT_EQ(bytes_of(dir_ / "a.h5"), bytes_of(dir_ / "b.h5"));
  EXPECT_FALSE(bytes_of(dir_ / "a.h5").empty());

  h5::write_entry(dir_ / "e1.h5", {{"t", sample_table()}, {"s", Scalar{1, "m"}}}, "k");
  h5::write_entry(dir_ / "e2.h5", {{"t", sample_table()}, {"s", Scalar{1, "m"}}}, "k");
  EXPECT_EQ(bytes_of(dir_ / "e1.h5"), bytes_of(dir_ / "e2.h5"));
}

TEST_F(Hdf5Store, RewriteReplacesAtomicallyAndLeavesNoTemporaries) {
  fs::path file = dir_ / "entry.h5";
  h5::write_entry(file, {{"s", Scalar{1, "m"}}}, "old");
  h5::write_entry(file, {{"s", Scalar{2, "m"}}}, "new");
  EXPECT_EQ(std::get<Scalar>(h5::read_entry(file, "new").at("s")).value, 2.0);
  h5::write_results(dir_ / "results.h5", sample_outputs(), sample_run());
  EXPECT_EQ(files(), (std::vector<std::string>{"entry.h5", "results.h5"}));
}

TEST_F(Hdf5Store, FailedWritesThrowAndLeaveNothingBehind) {
  fs::path missing = dir_ / "no" / "such" / "dir" / "results.h5";
  try {
    h5::write_results(missing, sample_outputs(), sample_run());
    FAIL() << "expected maic::Error";
  } catch (const maic::Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(missing));
  std::ofstream(dir_ / "plain") << "a file, not a directory";
  EXPECT_THROW(h5::write_entry(dir_ / "plain" / "entry.h5", {}, "k"), maic::Error);
  fs::remove(dir_ / "plain");

  // A failure in the middle of writing: the temporary goes, and an existing file survives.
  fs::path file = dir_ / "entry.h5";
  h5::write_entry(file, {{"s", Scalar{1, "m"}}}, "k");
  Table bad;
  bad.add("a/b", "m", std::vector<double>{1});
  EXPECT_THROW(h5::write_entry(file, {{"t", bad}}, "k"), maic::Error);
  Table nul;
  nul.add("s", std::vector<std::string>{std::string("a\0b", 3)});
  EXPECT_THROW(h5::write_entry(file, {{"t", nul}}, "k"), maic::Error);
  EXPECT_THROW(h5::write_results(dir_ / "r.h5", {{"dem", {{"t", bad}}}}, sample_run()),
               maic::Error);
  EXPECT_EQ(files(), std::vector<std::string>{"entry.h5"});
  EXPECT_EQ(std::get<Scalar>(h5::read_entry(file, "k").at("s")).value, 1.0);

  // Permissions do not stop root, so the read-only directory case only runs for other users.
  if (::geteuid() != 0) {
    fs::path ro = dir_ / "ro";
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(h5::write_results(ro / "results.h5", sample_outputs(), sample_run()), maic::Error);
    fs::permissions(ro, fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(ro));
  }
}

TEST_F(Hdf5Store, ReadEntryRejectsWrongKeyMissingAndForeignFiles) {
  fs::path file = dir_ / "entry.h5";
  h5::write_entry(file, {{"s", Scalar{1, "m"}}}, "right");
  try {
    h5::read_entry(file, "wrong");
    FAIL() << "expected maic::Error";
  } catch (const maic::Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("wrong"), std::string::npos) << msg;
  }
  EXPECT_THROW(h5::read_entry(dir_ / "absent.h5", "right"), maic::Error);
  std::ofstream(dir_ / "junk.h5") << "not an HDF5 file";
  EXPECT_THROW(h5::read_entry(dir_ / "junk.h5", "right"), maic::Error);
  // A results file is valid HDF5 but not an entry: it has no key.
  h5::write_results(dir_ / "results.h5", sample_outputs(), sample_run());
  EXPECT_THROW(h5::read_entry(dir_ / "results.h5", "right"), maic::Error);
  EXPECT_THROW(h5::read_node(dir_ / "absent.h5", "dem"), maic::Error);
}

TEST_F(Hdf5Store, FailuresPrintNothingAndRestoreHdf5ErrorPrinting) {
  std::ofstream(dir_ / "junk.h5") << "not an HDF5 file";
  H5E_auto2_t before = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before, &data);
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(h5::read_entry(dir_ / "junk.h5", "k"), maic::Error);
  EXPECT_THROW(h5::write_entry(dir_ / "no" / "dir.h5", {}, "k"), maic::Error);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  H5E_auto2_t after = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &data);
  EXPECT_EQ(before, after);
}

TEST_F(Hdf5Store, ReadEntryRejectsMalformedContent) {
  fs::path file = dir_ / "entry.h5";
  {
    Id f{H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    Id space{H5Screate(H5S_SCALAR), H5Sclose};
    Id type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type, H5T_VARIABLE);
    const char* key = "k";
    Id a{H5Acreate2(f, "key", type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    H5Awrite(a, type, &key);
    Id g{H5Gcreate2(f, "untyped", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  }
  try {
    h5::read_entry(file, "k");
    FAIL() << "expected maic::Error";
  } catch (const maic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("untyped"), std::string::npos) << e.what();
  }
}

TEST_F(Hdf5Store, ConcurrentWritersAreSafe) {
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] {
      for (int j = 0; j < 5; ++j) {
        h5::write_entry(dir_ / ("e" + std::to_string(i) + ".h5"), {{"t", sample_table()}}, "k");
        h5::write_entry(dir_ / "shared.h5", {{"t", sample_table()}}, "k");
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(files().size(), 5u);
  expect_same(sample_table(), h5::read_entry(dir_ / "shared.h5", "k").at("t"));
}
