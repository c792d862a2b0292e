// The CSV rules of the io plugin, on text and on files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "csv.hpp"
#include "maic/errors.hpp"

namespace {

namespace fs = std::filesystem;
using maic::Table;
using maic::io::read_csv;
using maic::io::read_csv_text;
using maic::io::write_csv;
using maic::io::write_csv_text;

std::string error_of(std::string_view text, const std::vector<std::string>& required = {}) {
  try {
    read_csv_text(text, "t.csv", required);
  } catch (const maic::InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CsvFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("maic_io_csv_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

// == compares -0.0 equal to 0.0; a round trip must keep the sign bit too.
void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << "row " << i << ": " << a[i] << " vs " << b[i];
}

Table awkward_table() {
  const double inf = std::numeric_limits<double>::infinity();
  Table t;
  t.add("velocity", "m/s",
        std::vector<double>{0.1, 1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308, -inf,
                            2.2250738585072014e-308, 123456789.123456789});
  t.add("force", "N",
        std::vector<double>{1e-300, 3.0, -2.5, 0.0, 6.02214076e23, inf, 1e22, 9007199254740993.0});
  t.add("ratio", "1", std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8});
  t.add("label", {"a,b", "say \"hi\"", "", " padded ", "#not a comment", "two\nlines", "plain",
                  "\xc3\xbcnicode"});
  return t;
}

TEST_F(CsvFiles, RoundTripIsExact) {
  const Table t = awkward_table();
  write_csv(t, dir / "t.csv", 17);
  const Table back = read_csv(dir / "t.csv");
  EXPECT_EQ(back, t);
  for (const char* name : {"velocity", "force", "ratio"})
    expect_same_bits(back.f64(name), t.f64(name));
}

TEST(Csv, RoundTripOfTextIsExactForFirstColumnStrings) {
  // Leading '#' and empty values in the first column must not read back as comments or blanks.
  Table t;
  t.add("s", {"#x", "", "  ", "1 2"});
  EXPECT_EQ(read_csv_text(write_csv_text(t), "t.csv"), t);
}

TEST(Csv, WritesHeaderWithUnitsAndShortestNumbers) {
  Table t;
  t.add("velocity", "m/s", std::vector<double>{0.1, 2.5})
      .add("n", "1", std::vector<std::int64_t>{3, -4});
  t.add("name", {"x", "y, z"});
  EXPECT_EQ(write_csv_text(t), "velocity[m/s],n,name\n0.1,3,x\n2.5,-4,\"y, z\"\n");
}

TEST(Csv, PrecisionLimitsSignificantDigits) {
  Table t;
  t.add("x", "m", std::vector<double>{1.0 / 3.0, 123456.0});
  EXPECT_EQ(write_csv_text(t, 3), "x[m]\n0.333\n1.23e+05\n");
}

TEST(Csv, Int64ColumnsReadBackAsFloat64) {
  Table t;
  t.add("count", "1", std::vector<std::int64_t>{1, 2});
  const Table back = read_csv_text(write_csv_text(t), "t.csv");
  EXPECT_EQ(back.f64("count"), (std::vector<double>{1.0, 2.0}));
}

TEST(Csv, DimensionlessColumnWhoseNameEndsInBracketKeepsItsName) {
  Table t;
  t.add("x[0]", "1", std::vector<double>{1.5});
  EXPECT_EQ(write_csv_text(t), "x[0][1]\n1.5\n");
  EXPECT_EQ(read_csv_text(write_csv_text(t), "t.csv"), t);
}

// Found by tests/fuzz/fuzz_csv: a header "d[um]# note[1]" reads as the dimensionless column
// "d[um]# note"; it was written back without its "[1]" and could not be read again.
TEST(Csv, DimensionlessColumnWithABracketInsideItsNameRoundTrips) {
  const Table t = read_csv_text("d[um]# note[1],y\n2,3\n", "t.csv");
  ASSERT_EQ(t.columns()[0].name(), "d[um]# note");
  EXPECT_EQ(write_csv_text(t), "d[um]# note[1],y\n2,3\n");
  EXPECT_EQ(read_csv_text(write_csv_text(t), "again.csv"), t);
}

// Found by tests/fuzz/fuzz_csv: a BOM after a comment line became an invisible first character
// of the first column's name (and vanished when the file was written and read again).
TEST(Csv, AByteOrderMarkAfterTheStartIsAnErrorAtItsCell) {
  try {
    read_csv_text("# note\n\xEF\xBB\xBFx,y\n1,2\n", "t.csv");
    ADD_FAILURE() << "accepted";
  } catch (const maic::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte order mark"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_csv_text("\xEF\xBB\xBFx,y\n1,2\n", "t.csv").columns()[0].name(), "x");
}

// A column name results.h5 cannot hold ('/' is HDF5's path separator; control characters,
// e.g. in a quoted header cell spanning lines, found by fuzz_csv) is an error at its cell,
// not a failed write after the whole run.
TEST(Csv, ColumnNamesResultsFilesCannotHoldAreErrorsAtTheirCell) {
  for (const char* text : {"x,v/v0\n1,2\n", "x,\"a\nb\"\n1,2\n", "x,\"a\x01b\"\n1,2\n",
                           "x,.\n1,2\n", "x,\"t\tab[m]\"\n1,2\n"}) {
    try {
      read_csv_text(text, "t.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const maic::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("t.csv:1:3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot be stored in results.h5"), std::string::npos)
          << e.what();
    }
  }
}

// Found by tests/fuzz/fuzz_csv: a lone CR in a text cell ("a\r\r\n" inside quotes read as
// "a\r\n", which then read back as "a\n"). A CR that does not end a line is an error at it.
TEST(Csv, ALoneCarriageReturnIsAnErrorAtItsPlace) {
  for (const char* text : {"x,y\n1,\"a\r\r\nb\"\n", "x,y\n1,a\rb\n"}) {
    try {
      read_csv_text(text, "t.csv");
      ADD_FAILURE() << "accepted";
    } catch (const maic::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("carriage return"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("t.csv:2:"), std::string::npos) << e.what();
    }
  }
  const Table t = read_csv_text("x,y\r\n1,\"a\r\nb\"\r\n", "t.csv");  // CRLF files still read
  EXPECT_EQ(t.str("y")[0], "a\nb");
}

TEST(Csv, ConvertsUnitsToSi) {
  const Table t =
      read_csv_text("force[mN],velocity[cm/s],d [ nm ],angle[deg]\n1.5,250,100,180\n", "t.csv");
  EXPECT_EQ(t.column("force").unit(), "N");
  EXPECT_EQ(t.f64("force")[0], 1.5e-3);
  EXPECT_EQ(t.column("velocity").unit(), "m/s");
  EXPECT_EQ(t.f64("velocity")[0], 2.5);
  EXPECT_EQ(t.column("d").unit(), "m");
  EXPECT_EQ(t.f64("d")[0], 1e-7);
  EXPECT_EQ(t.column("angle").unit(), "1");
  EXPECT_DOUBLE_EQ(t.f64("angle")[0], std::numbers::pi);
}

TEST(Csv, InfersFloatOrStringForColumnsWithoutUnit) {
  const Table t = read_csv_text(
      "id,label,mixed,blank,special,unitless[1]\n"
      "1, +2.5e3 ,a,,nan,7\n"
      "2,-1,3,x,-inf,8\n",
      "t.csv");
  EXPECT_EQ(t.column("id").type(), maic::ColumnType::Float64);
  EXPECT_EQ(t.column("id").unit(), "1");
  EXPECT_EQ(t.f64("label"), (std::vector<double>{2500.0, -1.0}));
  EXPECT_EQ(t.str("mixed"), (std::vector<std::string>{"a", "3"}));
  EXPECT_EQ(t.str("blank"), (std::vector<std::string>{"", "x"}));
  EXPECT_TRUE(std::isnan(t.f64("special")[0]));
  EXPECT_EQ(t.f64("special")[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.f64("unitless"), (std::vector<double>{7.0, 8.0}));
}

// Issue 16 item 14: one number syntax for YAML and data files. "Infinity", "INF", hex, a
// number cut at a NUL byte and "1e306 km" (finite, but not in metres) are refused in a column
// with a unit; without a unit they make the column text. Only write_csv's own "inf", "-inf" and
// "nan" are read as non-finite numbers (so its files read back).
TEST(Csv, OneNumberSyntaxRefusesHexInfinityAndOverflow) {
  for (const std::string cell : std::vector<std::string>{"Infinity", "INF", "0x10", "1e400",
                                                         "1e306", std::string("1\0", 2) + "5"}) {
    SCOPED_TRACE(cell);
    const std::string unit = cell == "1e306" ? "km" : "m";
    EXPECT_THROW(read_csv_text("x[" + unit + "]\n" + cell + "\n", "t.csv"), maic::InputError);
    if (cell.find('\0') != std::string::npos) {  // anywhere in the file: refused
      EXPECT_THROW(read_csv_text("x\n" + cell + "\n", "t.csv"), maic::InputError);
    } else if (cell != "1e306") {  // no unit: a text column (1e306 is a number there)
      const Table t = read_csv_text("x\n" + cell + "\n", "t.csv");
      EXPECT_EQ(t.column("x").type(), maic::ColumnType::String);
    }
  }
  const Table t = read_csv_text("x[m]\ninf\n-inf\nnan\n1e306\n", "t.csv");
  EXPECT_EQ(t.f64("x")[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.f64("x")[1], -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(t.f64("x")[2]));
  EXPECT_EQ(t.f64("x")[3], 1e306);
}

TEST(Csv, StringsAreKeptVerbatim) {
  const Table t = read_csv_text("name,x\n  spaced  ,1\n", "t.csv");
  EXPECT_EQ(t.str("name")[0], "  spaced  ");
}

TEST(Csv, HeaderOnlyGivesEmptyFloatColumns) {
  const Table t = read_csv_text("a[m],b\n", "t.csv");
  EXPECT_EQ(t.rows(), 0u);
  EXPECT_EQ(t.column("a").unit(), "m");
  EXPECT_EQ(t.column("b").type(), maic::ColumnType::Float64);
}

TEST(Csv, QuotedFields) {
  const Table t = read_csv_text(
      "name,\"x, as written [m]\"\n"
      "\"a,b\",1\n"
      "  \"say \"\"hi\"\"\"  , 2\n"
      "\"two\nlines\",3\n"
      "5\" pipe,4\n",
      "t.csv");
  EXPECT_EQ(t.str("name"),
            (std::vector<std::string>{"a,b", "say \"hi\"", "two\nlines", "5\" pipe"}));
  EXPECT_EQ(t.f64("x, as written"), (std::vector<double>{1, 2, 3, 4}));
}

TEST(Csv, CommentsBlankLinesAndCrlf) {
  const Table t = read_csv_text(
      "\xEF\xBB\xBF# made by hand\r\n"
      "\r\n"
      "x[m],name\r\n"
      "# a comment between rows\r\n"
      "1,\"a\r\nb\"\r\n"
      "   \r\n"
      "2,c\r\n"
      "\r\n",
      "t.csv");
  EXPECT_EQ(t.f64("x"), (std::vector<double>{1, 2}));
  EXPECT_EQ(t.str("name"), (std::vector<std::string>{"a\nb", "c"}));
}

TEST(Csv, LastLineWithoutNewline) {
  EXPECT_EQ(read_csv_text("x\n1\n2", "t.csv").f64("x"), (std::vector<double>{1, 2}));
  EXPECT_EQ(read_csv_text("x,y\r\n1,", "t.csv").str("y"), (std::vector<std::string>{""}));
}

TEST(CsvErrors, UnknownUnitPointsAtTheCell) {
  EXPECT_EQ(error_of("# units below\nt[s], v[furlong]\n"),
            "t.csv:2:6: error: column 'v': unknown unit 'furlong' in 'furlong'");
}

TEST(CsvErrors, MalformedHeaderCells) {
  EXPECT_EQ(error_of("a,b[m\n"),
            "t.csv:1:3: error: header cell 'b[m' is neither 'name' nor 'name[unit]': the unit "
            "must end the cell");
  EXPECT_EQ(error_of("a,b]\n"), "t.csv:1:3: error: header cell 'b]' has a ']' but no '['");
  EXPECT_EQ(error_of("a,,b\n"), "t.csv:1:3: error: column 2 of the header has no name");
  EXPECT_EQ(error_of("a,[m]\n"), "t.csv:1:3: error: column 2 of the header has no name");
}

TEST(CsvErrors, DuplicateColumn) {
  EXPECT_EQ(error_of("x,y,x[m]\n"),
            "t.csv:1:5: error: duplicate column 'x' (also cell 1 of the header)");
}

TEST(CsvErrors, RaggedRows) {
  EXPECT_EQ(error_of("a,b,c\n1,2,3\n1,2\n"), "t.csv:3:4: error: row has 2 fields, header has 3");
  EXPECT_EQ(error_of("a,b\n1,2,3\n"), "t.csv:2:5: error: row has 3 fields, header has 2");
  EXPECT_EQ(error_of("a,b\n1,2,\n"), "t.csv:2:5: error: row has 3 fields, header has 2");
  EXPECT_EQ(error_of("a,b\n\"x,y\"\n"), "t.csv:2:6: error: row has 1 field, header has 2");
}

TEST(CsvErrors, NonNumberInColumnWithUnit) {
  EXPECT_EQ(error_of("t,velocity[m/s]\n1,2\n2,abc\n"),
            "t.csv:3:3: error: 'abc' is not a number in column 'velocity'");
  EXPECT_EQ(error_of("v[m/s]\n\n"), "no error");
  EXPECT_EQ(error_of("v[m/s],w\n,1\n"), "t.csv:2:1: error: '' is not a number in column 'v'");
  EXPECT_EQ(error_of("v[m/s]\n1e999\n"),
            "t.csv:2:1: error: '1e999' is not a number (out of range) in column 'v'");
  EXPECT_EQ(error_of("v[m/s]\n+-1\n"), "t.csv:2:1: error: '+-1' is not a number in column 'v'");
}

TEST(CsvErrors, LinesAreCountedThroughMultiLineFields) {
  EXPECT_EQ(error_of("s,v[m]\n\"two\nlines\",1\nz,bad\n"),
            "t.csv:4:3: error: 'bad' is not a number in column 'v'");
}

TEST(CsvErrors, EmptyFileOrNoHeader) {
  EXPECT_EQ(error_of(""), "t.csv:1: error: the file is empty: expected a header line");
  EXPECT_EQ(error_of("# only\n\n  \n"),
            "t.csv:1: error: no header line: the file has only comments and blank lines");
}

TEST(CsvErrors, BadQuoting) {
  EXPECT_EQ(error_of("a\n\"abc\n"), "t.csv:2:1: error: quoted field has no closing '\"'");
  EXPECT_EQ(error_of("a,b\n\"x\"y z,2\n"),
            "t.csv:2:4: error: unexpected text 'y z' after the closing quote of a field");
}

TEST(CsvErrors, MissingRequiredColumns) {
  EXPECT_EQ(error_of("# header below\na,b\n1,2\n", {"b", "force", "time"}),
            "t.csv:2: error: missing columns 'force', 'time' (the header has 'a', 'b')");
  EXPECT_EQ(error_of("a\n", {"force"}),
            "t.csv:1: error: missing column 'force' (the header has 'a')");
  EXPECT_EQ(error_of("a,force[N]\n", {"force"}), "no error");
}

TEST_F(CsvFiles, ErrorsNameTheFile) {
  const fs::path p = dir / "bad.csv";
  std::ofstream(p) << "x[m]\nfive\n";
  try {
    read_csv(p);
    FAIL() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_EQ(e.where.file, p.string());
    EXPECT_EQ(e.where.line, 2);
    EXPECT_EQ(e.where.column, 1);
    EXPECT_EQ(std::string(e.what()),
              p.string() + ":2:1: error: 'five' is not a number in column 'x'");
  }
}

TEST_F(CsvFiles, FileNotFound) {
  const fs::path p = dir / "missing.csv";
  try {
    read_csv(p);
    FAIL() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_EQ(e.where.file, p.string());
    EXPECT_EQ(e.where.line, 0);
    EXPECT_EQ(std::string(e.what()), p.string() + ": error: file not found");
  }
  EXPECT_THROW(read_csv(dir), maic::InputError);
}

TEST_F(CsvFiles, WriteCreatesDirectoriesAndReplacesAtomically) {
  const fs::path p = dir / "a" / "b" / "t.csv";
  Table t;
  t.add("x", "m", std::vector<double>{1.0, 2.0});
  write_csv(t, p);
  EXPECT_EQ(slurp(p), "x[m]\n1\n2\n");
  Table u;
  u.add("y", {"new"});
  write_csv(u, p);
  EXPECT_EQ(slurp(p), "y\nnew\n");
  // Only the file itself: no temporary left behind.
  std::vector<fs::path> entries(fs::directory_iterator(p.parent_path()), fs::directory_iterator{});
  EXPECT_EQ(entries, std::vector<fs::path>{p});
}

TEST_F(CsvFiles, WriteFailuresAreReported) {
  Table t;
  t.add("x", "m", std::vector<double>{1.0});
  std::ofstream(dir / "file") << "not a directory";
  EXPECT_THROW(write_csv(t, dir / "file" / "t.csv"), maic::InputError);
  EXPECT_THROW(write_csv(Table{}, dir / "empty.csv"), maic::Error);
  EXPECT_THROW(write_csv(t, dir / "p.csv", 0), maic::Error);
  EXPECT_THROW(write_csv(t, dir / "p.csv", 18), maic::Error);
  EXPECT_FALSE(fs::exists(dir / "empty.csv"));
}

}  // namespace
