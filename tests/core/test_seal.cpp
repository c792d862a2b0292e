// Issue 16 item 10: `maic show` on a corrupted results.h5 crashed in 34 of 180 trials inside
// HDF5. A results file now carries the XXH3-128 of its bytes in HDF5's user block (seal.hpp),
// checked before HDF5 parses anything: every flipped byte and every truncation is an error
// naming the file, and `maic show` / `maic report` exit 2 with it.
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hdf5_store.hpp"
#include "maic/errors.hpp"
#include "seal.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
namespace h5 = maic::h5;
using maic::Scalar;
using maic::Table;
using maic::test::ScratchDir;
using maic::test::slurp;

namespace {

std::map<std::string, h5::DatumMap> outputs() {
  Table t;
  t.add("x", "m", std::vector<double>{1.0, 2.0, 3.0});
  t.add("label", std::vector<std::string>{"a", "b", "c"});
  return {{"node", {{"table", t}, {"energy", Scalar{2.5, "J"}}}}};
}

h5::RunRecord run_record() {
  h5::RunRecord r;
  r.workflow_text = "maic: 1\n";
  r.status = "ok";
  return r;
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST(Seal, ResultsFileIsSealedAndStillPlainHdf5) {
  ScratchDir d;
  const fs::path file = d.path() / "results.h5";
  h5::write_results(file, outputs(), run_record());
  const std::string bytes = slurp(file);
  ASSERT_GT(bytes.size(), h5::kSealBlock);
  EXPECT_EQ(bytes.compare(0, 16, "maic-sealed-hdf5"), 0);
  EXPECT_NO_THROW(h5::verify_sealed(file));
  // An outside reader (the HDF5 C API, as h5py) finds the file behind the user block.
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  hid_t fcpl = H5Fget_create_plist(f);
  hsize_t block = 0;
  H5Pget_userblock(fcpl, &block);
  EXPECT_EQ(block, h5::kSealBlock);
  H5Pclose(fcpl);
  H5Fclose(f);
  EXPECT_DOUBLE_EQ(std::get<Scalar>(h5::read_node(file, "node").at("energy")).value, 2.5);
  EXPECT_EQ(h5::read_nodes(file).at("node").size(), 2u);
}

TEST(Seal, EveryFlippedByteIsAnErrorNotData) {
  ScratchDir d;
  const fs::path good = d.path() / "good.h5";
  h5::write_results(good, outputs(), run_record());
  const std::string bytes = slurp(good);
  const fs::path bad = d.path() / "bad.h5";
  int refused = 0, tried = 0;
  // Every byte of the header block (the checksum line and its NUL padding), every 7th after.
  for (std::size_t i = 0; i < bytes.size(); i += (i < h5::kSealBlock ? 1 : 7)) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x10);
    write_bytes(bad, flipped);
    ++tried;
    try {
      h5::read_node(bad, "node");
    } catch (const maic::Error& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << i << ": " << e.what();
    }
  }
  EXPECT_EQ(refused, tried);
  EXPECT_GT(tried, 100);
}

TEST(Seal, TruncatedOrExtendedFileIsRefused) {
  ScratchDir d;
  const fs::path file = d.path() / "results.h5";
  h5::write_results(file, outputs(), run_record());
  const std::string bytes = slurp(file);
  for (std::size_t keep : {bytes.size() - 1, bytes.size() / 2, h5::kSealBlock + 3}) {
    write_bytes(file, bytes.substr(0, keep));
    EXPECT_THROW(h5::verify_sealed(file), maic::Error) << keep;
  }
  write_bytes(file, bytes + "tail");
  try {
    h5::verify_sealed(file);
    ADD_FAILURE() << "an extended file was accepted";
  } catch (const maic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated or appended"), std::string::npos) << e.what();
  }
  write_bytes(file, bytes.substr(0, 100));  // inside the header: no HDF5 behind it
  EXPECT_THROW(h5::verify_sealed(file), maic::Error);
  write_bytes(file, "not an HDF5 file at all\n");
  EXPECT_THROW(h5::read_node(file, "node"), maic::Error);
}

TEST(Seal, UnsealedHdf5FilesAreRefusedWithAHint) {
  // An HDF5 file without the checksum (an older maic's results) is refused: damaged, it could
  // crash HDF5. The message says how to get a checked one.
  ScratchDir d;
  const fs::path file = d.path() / "entry.h5";
  h5::write_entry(file, {{"energy", Scalar{1.5, "J"}}}, "k");
  try {
    h5::read_node(file, "node");
    ADD_FAILURE() << "an unsealed file was read";
  } catch (const maic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no maic checksum"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rerun its workflow"), std::string::npos) << e.what();
  }
}

TEST(Seal, ShowAndReportRefuseADamagedResultsFile) {
  ScratchDir d;
  const fs::path out = d.path() / "out";
  fs::create_directories(out);
  h5::write_results(out / "results.h5", outputs(), run_record());
  ASSERT_EQ(maic::test::maic("show " + out.string()).status, 0);
  std::string bytes = slurp(out / "results.h5");
  bytes[bytes.size() - 40] ^= 0x01;
  write_bytes(out / "results.h5", bytes);
  for (const char* cmd : {"show ", "report "}) {
    const auto r = maic::test::maic(std::string(cmd) + out.string());
    EXPECT_EQ(r.status, 2) << cmd << r.out;
    EXPECT_NE(r.out.find("is damaged"), std::string::npos) << cmd << r.out;
  }
  EXPECT_FALSE(fs::exists(out / "report")) << "the report wrote from a damaged file";
}
