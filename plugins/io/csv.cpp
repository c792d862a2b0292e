#include "csv.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <variant>

#include "maic/errors.hpp"
#include "maic/units.hpp"

namespace maic::io {
namespace fs = std::filesystem;
namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string quoted_name(std::string_view s) {
  return "'" + std::string(s) + "'";
}

struct Field {
  std::string text;
  int line = 0;
  int column = 0;
};

struct Record {
  std::vector<Field> fields;
  int line = 0;
  int end_column = 0;  // just past the record's last character, for "too few fields"
};

// Splits the text into records. It keeps its own line and column so that errors point into the
// file even after a quoted field that spans lines.
class Reader {
 public:
  Reader(std::string_view text, const std::string& label) : s_(text), label_(label) {
    if (s_.starts_with("\xEF\xBB\xBF")) s_.remove_prefix(3);  // spreadsheets write a BOM
  }

  // The next record that is not a comment or a blank line; false at the end of the text.
  bool next(Record& r) {
    while (pos_ < s_.size() && (s_[pos_] == '#' || blank_line())) skip_line();
    if (pos_ >= s_.size()) return false;
    r.fields.clear();
    r.line = line_;
    for (;;) {
      r.fields.push_back(field());
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      r.end_column = column();
      end_line();
      return true;
    }
  }

  bool skipped_anything() const { return line_ > 1; }

 private:
  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }
  Location here() const { return Location{label_, line_, column()}; }

  bool at_eol(std::size_t p) const {
    if (p >= s_.size() || s_[p] == '\n') return true;
    return s_[p] == '\r' && (p + 1 == s_.size() || s_[p + 1] == '\n');
  }
  bool blank_line() const {
    std::size_t p = pos_;
    while (p < s_.size() && is_blank(s_[p])) ++p;
    return at_eol(p);
  }
  void new_line() {
    ++line_;
    line_start_ = pos_;
  }
  void end_line() {
    if (pos_ < s_.size() && s_[pos_] == '\r') ++pos_;
    if (pos_ < s_.size() && s_[pos_] == '\n') ++pos_;
    new_line();
  }
  void skip_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
    if (pos_ < s_.size()) ++pos_;
    new_line();
  }

  Field field() {
    Field f{{}, line_, column()};
    std::size_t p = pos_;
    while (p < s_.size() && is_blank(s_[p])) ++p;
    if (p < s_.size() && s_[p] == '"') {
      pos_ = p;
      f.column = column();
      quoted(f);
      while (pos_ < s_.size() && is_blank(s_[pos_])) ++pos_;
      if (pos_ < s_.size() && s_[pos_] != ',' && !at_eol(pos_)) {
        std::size_t end = pos_;
        while (end < s_.size() && s_[end] != ',' && !at_eol(end)) ++end;
        throw InputError(here(), "unexpected text " + quoted_name(s_.substr(pos_, end - pos_)) +
                                     " after the closing quote of a field");
      }
      return f;
    }
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != ',' && !at_eol(pos_)) {
      if (s_[pos_] == '\r') throw lone_carriage_return();
      ++pos_;
    }
    f.text.assign(s_.substr(start, pos_ - start));
    return f;
  }

  // A CR that does not end a line (CRLF) has no meaning in a CSV file and would not survive a
  // write and read back (CRLF inside quotes reads as LF; found by fuzz_csv).
  InputError lone_carriage_return() const {
    return InputError(here(), "a carriage return (\\r) that is not part of a CRLF line break");
  }

  void quoted(Field& f) {
    const Location open = here();
    ++pos_;
    for (;;) {
      if (pos_ >= s_.size()) throw InputError(open, "quoted field has no closing '\"'");
      const char c = s_[pos_++];
      if (c == '"') {
        if (pos_ >= s_.size() || s_[pos_] != '"') return;
        ++pos_;
      } else if (c == '\r' && pos_ < s_.size() && s_[pos_] == '\n') {
        continue;  // a CRLF inside quotes is the same line break as an LF
      } else if (c == '\r') {
        --pos_;
        throw lone_carriage_return();
      } else if (c == '\n') {
        new_line();
      }
      f.text += c;
    }
  }

  std::string_view s_;
  const std::string& label_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

// std::errc::invalid_argument when the text is not a number at all.
// The workflows' number syntax (maic::parse_decimal: no "Infinity", "0x10", "1e400" or a text
// cut at a NUL; issue 16 item 14), plus exactly the three spellings of non-finite values that
// write_csv itself produces ("inf", "-inf", "nan"): a results table may hold a time never
// reached, and a file maic wrote must read back bit for bit.
std::errc parse_number(std::string_view s, double& out) {
  s = trim(s);
  if (s == "inf" || s == "-inf" || s == "nan") {
    out = s == "nan" ? std::numeric_limits<double>::quiet_NaN()
                     : (s[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return std::errc();
  }
  bool too_large = false;
  if (parse_decimal(s, out, &too_large)) return std::errc();
  return too_large ? std::errc::result_out_of_range : std::errc::invalid_argument;
}

// Prefixes make most factors 1e-n, which no double holds exactly. Dividing by 10^n (exact up to
// 1e22) rounds once, like reading "1.5e-3" would; multiplying by the double nearest 1e-3 can land
// one ulp off.
double to_si(double x, double factor) {
  const long n = factor > 0.0 && factor < 1.0 ? std::lround(-std::log10(factor)) : 0;
  if (n > 0 && n <= 22) {
    double power = 1.0;
    for (long i = 0; i < n; ++i) power *= 10.0;
    if (factor == 1.0 / power) return x / power;
  }
  return x * factor;
}

struct ColumnBuilder {
  std::string name;
  bool has_unit = false;
  double factor = 1.0;
  std::string unit = "1";
  bool numeric = true;
  std::vector<double> numbers;
  std::vector<std::string> texts;  // columns without a unit, in case they turn out to be text
};

ColumnBuilder parse_header_cell(const Field& f, const std::string& label, std::size_t index) {
  const Location at{label, f.line, f.column};
  const std::string_view cell = trim(f.text);
  // Only the file's first bytes may be a BOM (skipped by the Reader); one after a comment line
  // would become an invisible part of a name (found by fuzz_csv)
  if (cell.find("\xEF\xBB\xBF") != std::string_view::npos)
    throw InputError(at, "header cell " + quoted_name(cell) +
                             " holds a byte order mark (U+FEFF, invisible); only the file's "
                             "first bytes may be one");
  ColumnBuilder c;
  std::string_view unit;
  if (cell.ends_with(']')) {
    // The last '[' opens the unit, so a name may itself end in brackets: "x[0][m]".
    const std::size_t open = cell.rfind('[');
    if (open == std::string_view::npos)
      throw InputError(at, "header cell " + quoted_name(cell) + " has a ']' but no '['");
    c.name = trim(cell.substr(0, open));
    unit = trim(cell.substr(open + 1, cell.size() - open - 2));
    c.has_unit = true;
  } else if (cell.find('[') != std::string_view::npos) {
    throw InputError(at, "header cell " + quoted_name(cell) +
                             " is neither 'name' nor 'name[unit]': the unit must end the cell");
  } else {
    c.name = cell;
  }
  if (c.name.empty())
    throw InputError(at, "column " + std::to_string(index + 1) + " of the header has no name");
  // A column becomes a dataset of results.h5 (core/src/hdf5_store.cpp): a name it cannot hold
  // would fail the write after the whole run (issue 16 item 5; control characters found by
  // fuzz_csv also broke the write-and-read-back round trip)
  const bool control = std::any_of(c.name.begin(), c.name.end(), [](char ch) {
    return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f;
  });
  if (control || c.name == "." || c.name.find('/') != std::string::npos)
    throw InputError(at, "column name " + quoted_name(c.name) +
                             " cannot be stored in results.h5: no '/', no control characters "
                             "(tab, newline, ...) and not '.' alone");
  if (c.has_unit) {
    try {
      const Quantity q = parse_unit(unit);
      c.factor = q.value;
      c.unit = q.dimension.si_unit();
    } catch (const UnitError& e) {
      throw InputError(at, "column " + quoted_name(c.name) + ": " + e.what());
    }
  }
  return c;
}

void add_value(ColumnBuilder& c, const Field& f, const std::string& label) {
  double x = 0.0;
  const std::errc ec = parse_number(f.text, x);
  if (c.has_unit) {
    if (ec != std::errc())
      throw InputError(Location{label, f.line, f.column},
                       quoted_name(f.text) + " is not a number" +
                           (ec == std::errc::result_out_of_range ? " (out of range)" : "") +
                           " in column " + quoted_name(c.name));
    const double si = to_si(x, c.factor);
    if (std::isfinite(x) && !std::isfinite(si))  // "1e306 km": no double holds it in metres
      throw InputError(Location{label, f.line, f.column}, quoted_name(f.text) + " in column " +
                                                              quoted_name(c.name) +
                                                              " is out of range in SI units");
    c.numbers.push_back(si);
    return;
  }
  c.texts.push_back(f.text);
  if (c.numeric && ec == std::errc()) {
    c.numbers.push_back(x);
  } else {
    c.numeric = false;
    c.numbers.clear();
  }
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + quoted_name(n);
  return out;
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

bool needs_quotes(std::string_view s) {
  // Unquoted, a leading '#' starts a comment, an empty value alone on its line is a blank line
  // and blanks before a '"' open a quoted field.
  return s.empty() || s.find_first_of(",\"\r\n") != std::string_view::npos || s.front() == '#' ||
         is_blank(s.front()) || is_blank(s.back());
}

void put_field(std::string& out, std::string_view s) {
  if (!needs_quotes(s)) {
    out += s;
    return;
  }
  out += '"';
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

std::string header_cell(const Column& c) {
  if (c.type() == ColumnType::String) return c.name();
  // A bracket anywhere in the name needs the unit written, or the name would read as one
  // ("d[um]# note" with unit 1; found by fuzz_csv).
  if (c.unit() == "1" && c.name().find_first_of("[]") == std::string::npos) return c.name();
  return c.name() + "[" + c.unit() + "]";
}

void put_number(std::string& out, double x, int precision) {
  char buf[64];
  const auto r = precision >= 17 ? std::to_chars(buf, buf + sizeof buf, x)
                                 : std::to_chars(buf, buf + sizeof buf, x,
                                                 std::chars_format::general, precision);
  out.append(buf, r.ptr);
}

void put_number(std::string& out, std::int64_t x, int) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

void put_number(std::string& out, const std::string& s, int) {
  put_field(out, s);
}

}  // namespace

Table read_csv_text(std::string_view text, const std::string& label,
                    const std::vector<std::string>& required) {
  // A NUL byte is no text a cell may hold: it cut numbers short and made names HDF5 cannot
  // store (issue 16 items 5 and 14).
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const std::size_t line_start = text.rfind('\n', nul);
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    const auto column =
        static_cast<int>(nul - (line_start == std::string_view::npos ? 0 : line_start + 1)) + 1;
    throw InputError(Location{label, static_cast<int>(line), column}, "a NUL byte in the file");
  }
  Reader reader(text, label);
  Record header;
  if (!reader.next(header))
    throw InputError(Location{label, 1},
                     reader.skipped_anything()
                         ? "no header line: the file has only comments and blank lines"
                         : "the file is empty: expected a header line");

  std::vector<ColumnBuilder> columns;
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    ColumnBuilder c = parse_header_cell(header.fields[i], label, i);
    for (std::size_t j = 0; j < columns.size(); ++j)
      if (columns[j].name == c.name)
        throw InputError(Location{label, header.line, header.fields[i].column},
                         "duplicate column " + quoted_name(c.name) + " (also cell " +
                             std::to_string(j + 1) + " of the header)");
    columns.push_back(std::move(c));
  }

  std::vector<std::string> missing, names;
  for (const auto& c : columns) names.push_back(c.name);
  for (const auto& want : required)
    if (std::find(names.begin(), names.end(), want) == names.end()) missing.push_back(want);
  if (!missing.empty())
    throw InputError(Location{label, header.line},
                     std::string(missing.size() == 1 ? "missing column " : "missing columns ") +
                         join_names(missing) + " (the header has " + join_names(names) + ")");

  Record row;
  while (reader.next(row)) {
    if (row.fields.size() != columns.size()) {
      const int column =
          row.fields.size() > columns.size() ? row.fields[columns.size()].column : row.end_column;
      throw InputError(Location{label, row.line, column},
                       "row has " + plural(row.fields.size(), "field") + ", header has " +
                           std::to_string(columns.size()));
    }
    for (std::size_t i = 0; i < columns.size(); ++i) add_value(columns[i], row.fields[i], label);
  }

  Table table;
  for (auto& c : columns) {
    if (c.has_unit || c.numeric)
      table.add(std::move(c.name), std::move(c.unit), std::move(c.numbers));
    else
      table.add(std::move(c.name), std::move(c.texts));
  }
  return table;
}

Table read_csv(const fs::path& file, const std::vector<std::string>& required) {
  const Location at{file.string()};
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(at, "is a directory, not a CSV file");
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(at, fs::exists(file, ec)
                             ? "cannot open the file: " + std::generic_category().message(err)
                             : std::string("file not found"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(at, "cannot read the file");
  return read_csv_text(text.str(), file.string(), required);
}

std::string write_csv_text(const Table& table, int precision) {
  if (precision < 1 || precision > 17)
    throw Error("CSV precision must be 1 to 17 significant digits, not " +
                std::to_string(precision));
  if (table.num_columns() == 0) throw Error("cannot write a table with no columns as CSV");
  std::string out;
  for (std::size_t i = 0; i < table.num_columns(); ++i) {
    if (i > 0) out += ',';
    put_field(out, header_cell(table.columns()[i]));
  }
  out += '\n';
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t i = 0; i < table.num_columns(); ++i) {
      if (i > 0) out += ',';
      std::visit([&](const auto& values) { put_number(out, values[r], precision); },
                 table.columns()[i].data());
    }
    out += '\n';
  }
  return out;
}

void write_csv(const Table& table, const fs::path& file, int precision) {
  const std::string text = write_csv_text(table, precision);
  const Location at{file.string()};
  std::error_code ec;
  if (file.has_parent_path()) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw InputError(at, "cannot create its directory: " + ec.message());
  }
  // A reader (or a concurrent writer) sees the old file or the new one, never half of one.
  static std::atomic<unsigned> counter{0};
  std::string tmp_name = file.filename().string();
  tmp_name.insert(0, 1, '.');
  tmp_name += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const fs::path tmp = file.parent_path() / tmp_name;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(at, "cannot create the file: " + std::generic_category().message(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) {
    fs::remove(tmp, ec);
    throw InputError(at, "cannot write the file");
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(at, "cannot replace the file: " + ec.message());
  }
}

}  // namespace maic::io
