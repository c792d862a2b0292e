// `maic show DIR NAME...`: several nodes or ports in one call, `--csv` for every row at full
// precision (the doubles read back bit for bit), and a name that is not there refused before
// anything is printed.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hdf5_store.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
namespace h5 = maic::h5;
using maic::Scalar;
using maic::Table;
using maic::test::ScratchDir;

namespace {

// 0.1 + 0.2 and 1/3 need 17 significant digits to read back exactly; "a,b" needs quoting.
fs::path write_results(const ScratchDir& d) {
  const fs::path out = d.path() / "out";
  fs::create_directories(out);
  Table t;
  t.add("x", "m", std::vector<double>{0.1 + 0.2, 1.0 / 3.0});
  t.add("label", std::vector<std::string>{"a,b", "plain"});
  h5::RunRecord r;
  r.workflow_text = "maic: 1\n";
  r.status = "ok";
  h5::write_results(out / "results.h5",
                    {{"first", {{"table", t}, {"energy", Scalar{2.5, "J"}}}},
                     {"second", {{"count", Scalar{7.0, "1"}}}}},
                    r);
  return out;
}

}  // namespace

TEST(ShowCommand, SeveralNamesInOneCall) {
  ScratchDir d;
  const fs::path out = write_results(d);
  const auto r = maic::test::maic("show " + out.string() + " first.energy second");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "first.energy = 2.5 J\nsecond.count = 7\n");
}

TEST(ShowCommand, CsvHasEveryRowAtFullPrecision) {
  ScratchDir d;
  const fs::path out = write_results(d);
  const auto r = maic::test::maic("show " + out.string() + " first.table first.energy --csv");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("# first.table\nx[m],label\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(",\"a,b\"\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n\n# first.energy\nvalue[J]\n2.5\n"), std::string::npos) << r.out;
  // the numbers read back to the same doubles
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);  // # first.table
  std::getline(lines, line);  // header
  std::getline(lines, line);
  EXPECT_EQ(std::strtod(line.substr(0, line.find(',')).c_str(), nullptr), 0.1 + 0.2) << line;
  std::getline(lines, line);
  EXPECT_EQ(std::strtod(line.substr(0, line.find(',')).c_str(), nullptr), 1.0 / 3.0) << line;
}

TEST(ShowCommand, AMissingNameIsRefusedBeforeAnythingIsPrinted) {
  ScratchDir d;
  const fs::path out = write_results(d);
  for (const char* names : {" first.energy first.nope", " first.energy third"}) {
    const auto r = maic::test::maic("show " + out.string() + names);
    EXPECT_EQ(r.status, 2) << names << ": " << r.out;
    EXPECT_EQ(r.out.find("first.energy ="), std::string::npos) << names << ": " << r.out;
    EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
  }
}
