// Unit strings to SI. A factor is kept as a mantissa times an integer power of ten, so prefixes
// and decimal units ("g", "cm^3", "bar") combine exactly and only the final conversion to double
// rounds, once: "nm" is the double nearest 1e-9 and "g/cm^3" is exactly 1000.
#include "maic/units.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <system_error>

#include "maic/errors.hpp"

namespace maic {
namespace {

constexpr long double kPi = std::numbers::pi_v<long double>;

struct UnitDef {
  std::string_view symbol;
  long double mantissa;
  int exp10;
  Dimension dim;
  bool prefixable;
};

// Whole symbols are matched before prefix+symbol, so "min", "mol", "cd", "Pa", "Gs", "dyn" and
// "h" (hour) win over a prefix reading. No day ("d" is deci) and no oersted (it is an H field in
// cgs, not a flux density, and would be silently wrong here).
constexpr UnitDef kUnits[] = {
    {"m", 1, 0, dim::length, true},
    {"g", 1, -3, dim::mass, true},
    {"s", 1, 0, dim::time, true},
    {"A", 1, 0, dim::current, true},
    {"K", 1, 0, dim::temperature, true},
    {"mol", 1, 0, dim::amount, true},
    {"cd", 1, 0, dim::luminous_intensity, true},
    {"Hz", 1, 0, dim::frequency, true},
    {"N", 1, 0, dim::force, true},
    {"Pa", 1, 0, dim::pressure, true},
    {"J", 1, 0, dim::energy, true},
    {"W", 1, 0, dim::power, true},
    {"C", 1, 0, dim::charge, true},
    {"V", 1, 0, dim::voltage, true},
    {"T", 1, 0, dim::magnetic_flux_density, true},
    {"Wb", 1, 0, dim::voltage* dim::time, true},
    {"H", 1, 0, dim::voltage* dim::time / dim::current, true},
    {"ohm", 1, 0, dim::voltage / dim::current, true},
    {"\u03a9", 1, 0, dim::voltage / dim::current, true},  // Greek capital omega
    {"\u2126", 1, 0, dim::voltage / dim::current, true},  // ohm sign
    {"L", 1, -3, dim::volume, true},
    {"min", 60, 0, dim::time, false},
    {"h", 3600, 0, dim::time, false},
    {"eV", 1.602176634e-19L, 0, dim::energy, true},  // exact since the 2019 SI
    {"erg", 1, -7, dim::energy, false},
    {"dyn", 1, -5, dim::force, false},
    {"emu", 1, -3, dim::magnetic_moment, true},  // "memu" is common in magnetometry
    {"G", 1, -4, dim::magnetic_flux_density, true},
    {"Gs", 1, -4, dim::magnetic_flux_density, true},
    {"bar", 1, 5, dim::pressure, true},
    {"atm", 101325, 0, dim::pressure, false},
    {"\u00c5", 1, -10, dim::length, false},  // Latin capital A with ring
    {"\u212b", 1, -10, dim::length, false},  // angstrom sign
    {"angstrom", 1, -10, dim::length, false},
    {"rad", 1, 0, dim::none, true},
    {"deg", kPi / 180, 0, dim::none, false},
    {"\u00b0", kPi / 180, 0, dim::none, false},
    {"rpm", 2 * kPi / 60, 0, dim::frequency, false},
    {"%", 1, -2, dim::none, false},
    {"turns", 1, 0, dim::none, false},  // "A turns/m" is A/m
    {"turn", 1, 0, dim::none, false},
};

struct Prefix {
  std::string_view symbol;
  int exp10;
};

// "da" before "d" so that "dam" is a decametre.
constexpr Prefix kPrefixes[] = {
    {"da", 1},  {"y", -24}, {"z", -21}, {"a", -18},     {"f", -15},
    {"p", -12}, {"n", -9},  {"u", -6},  {"\u00b5", -6}, {"\u03bc", -6},  // micro sign, Greek mu
    {"m", -3},  {"c", -2},  {"d", -1},  {"h", 2},       {"k", 3},
    {"M", 6},   {"G", 9},   {"T", 12},  {"P", 15},      {"E", 18},
};

// Exponents in int rather than Dimension's int8, so "m^100 m^100" is an error, not a wrap.
struct Factor {
  long double mantissa = 1.0L;
  int exp10 = 0;
  std::array<int, 7> dim{};

  // False when an exponent would leave +-99 (the largest one a unit may be written with, so
  // that every dimension's SI unit parses again; found by fuzz_csv: "cPa63s" gave s^-125) or
  // the power of ten +-9999 (nested powers overflowed int before).
  [[nodiscard]] bool multiply(const Factor& o, int power) {
    for (int i = 0; i < std::abs(power); ++i)
      mantissa = power > 0 ? mantissa * o.mantissa : mantissa / o.mantissa;
    const long long e = exp10 + static_cast<long long>(o.exp10) * power;
    if (e < -9999 || e > 9999) return false;
    exp10 = static_cast<int>(e);
    for (std::size_t i = 0; i < 7; ++i) {
      const long long d = dim[i] + static_cast<long long>(o.dim[i]) * power;
      if (d < -99 || d > 99) return false;
      dim[i] = static_cast<int>(d);
    }
    return true;
  }
};

[[noreturn]] void fail(const std::string& what, std::string_view context) {
  throw UnitError(what + " in '" + std::string(context) + "'");
}

const UnitDef* find_unit(std::string_view symbol) {
  for (const UnitDef& u : kUnits)
    if (u.symbol == symbol) return &u;
  return nullptr;
}

Factor make_factor(const UnitDef& u, int prefix_exp10) {
  Factor f;
  f.mantissa = u.mantissa;
  f.exp10 = u.exp10 + prefix_exp10;
  for (std::size_t i = 0; i < 7; ++i) f.dim[i] = u.dim.exponents[i];
  return f;
}

bool resolve(std::string_view atom, Factor& out) {
  if (const UnitDef* u = find_unit(atom)) {
    out = make_factor(*u, 0);
    return true;
  }
  for (const Prefix& p : kPrefixes) {
    if (atom.size() <= p.symbol.size() || !atom.starts_with(p.symbol)) continue;
    const UnitDef* u = find_unit(atom.substr(p.symbol.size()));
    if (u && u->prefixable) {
      out = make_factor(*u, p.exp10);
      return true;
    }
  }
  return false;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Grammar: expression = group {'/' group}; group = factor {[sep] factor}; factor = (atom | "1" |
// '(' expression ')') [exponent]. So "kg/m s" is kg/(m s), and each '/' starts a new denominator.
class Parser {
 public:
  Parser(std::string_view unit, std::string_view context) : s_(unit), context_(context) {}

  Factor parse() {
    Factor f = expression();
    if (pos_ < s_.size()) fail(s_[pos_] == ')' ? "unbalanced ')'" : unexpected(), context_);
    return f;
  }

 private:
  static constexpr std::string_view kDot = "\u00b7";  // middle dot, a product
  static constexpr int kMaxDepth = 4;

  bool at(char c) const { return pos_ < s_.size() && s_[pos_] == c; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }
  bool eat_times() {
    if (at('*')) return ++pos_, true;
    if (s_.substr(pos_).starts_with(kDot)) return pos_ += kDot.size(), true;
    return false;
  }
  bool atom_char() const {
    if (pos_ >= s_.size() || s_.substr(pos_).starts_with(kDot)) return false;
    const auto c = static_cast<unsigned char>(s_[pos_]);
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '%' || c >= 0x80;
  }
  std::string unexpected() const {
    std::size_t n = 1;  // whole UTF-8 sequence, so the message stays valid text
    while (pos_ + n < s_.size() && (static_cast<unsigned char>(s_[pos_ + n]) & 0xC0) == 0x80) ++n;
    return "unexpected '" + std::string(s_.substr(pos_, n)) + "'";
  }

  Factor expression() {
    Factor f = group();
    while (at('/')) {
      ++pos_;
      if (!f.multiply(group(), -1)) fail("exponent out of range (at most 99)", context_);
    }
    return f;
  }

  Factor group() {
    skip_space();
    Factor f = factor();
    for (;;) {
      skip_space();
      if (eat_times()) {
        skip_space();
      } else if (pos_ == s_.size() || at('/') || at(')')) {
        return f;
      }
      if (!f.multiply(factor(), 1)) fail("exponent out of range (at most 99)", context_);
    }
  }

  Factor factor() {
    if (pos_ == s_.size()) fail("missing unit at the end", context_);
    Factor f;
    if (at('(')) {
      if (++depth_ > kMaxDepth) fail("parentheses nested too deeply", context_);
      ++pos_;
      f = expression();
      skip_space();
      if (!at(')')) fail("missing ')'", context_);
      ++pos_;
      --depth_;
    } else if (is_digit(s_[pos_])) {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
      // Only "1" (as in "1/s"): a number inside a unit is almost always a typo.
      if (s_.substr(start, pos_ - start) != "1")
        fail("unexpected number '" + std::string(s_.substr(start, pos_ - start)) + "'", context_);
    } else if (atom_char()) {
      const std::size_t start = pos_;
      while (atom_char()) ++pos_;
      const std::string_view atom = s_.substr(start, pos_ - start);
      if (!resolve(atom, f)) fail("unknown unit '" + std::string(atom) + "'", context_);
    } else {
      fail(at('/') || at(')') ? "missing unit before '" + std::string(1, s_[pos_]) + "'"
                              : unexpected(),
           context_);
    }
    Factor powered;
    if (!powered.multiply(f, exponent())) fail("exponent out of range (at most 99)", context_);
    return powered;
  }

  // "^2", "^-1", and the bare "2" / "-1" of "m2 s-1"; a sign must touch its digits.
  int exponent() {
    bool caret = at('^');
    if (caret) ++pos_;
    int sign = 1;
    if ((at('-') || at('+')) && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1])) {
      sign = at('-') ? -1 : 1;
      ++pos_;
    }
    if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
      if (caret) fail("missing exponent after '^'", context_);
      return 1;
    }
    int n = 0;
    while (pos_ < s_.size() && is_digit(s_[pos_])) {
      n = n * 10 + (s_[pos_++] - '0');
      if (n > 99) fail("exponent too large", context_);
    }
    return sign * n;
  }

  std::string_view s_;
  std::string_view context_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

// Powers of ten up to 1e22 are exact doubles, so one multiplication or division rounds once.
double scale(long double mantissa, int exp10) {
  const auto m = static_cast<double>(mantissa);
  const int n = std::abs(exp10);
  if (static_cast<long double>(m) == mantissa && n <= 22) {
    double p = 1.0;
    for (int i = 0; i < n; ++i) p *= 10.0;
    return exp10 >= 0 ? m * p : m / p;
  }
  long double p = 1.0L;  // exact in long double up to 1e27
  for (int i = 0; i < n; ++i) p *= 10.0L;
  return static_cast<double>(exp10 >= 0 ? mantissa * p : mantissa / p);
}

Quantity finish(const Factor& f, long double number, std::string_view context) {
  Quantity q;
  q.value = scale(number * f.mantissa, f.exp10);
  if (!std::isfinite(q.value)) fail("value out of range", context);
  for (std::size_t i = 0; i < 7; ++i) {
    if (f.dim[i] < -99 || f.dim[i] > 99) fail("exponent out of range (at most 99)", context);
    q.dimension.exponents[i] = static_cast<std::int8_t>(f.dim[i]);
  }
  return q;
}

struct Parsed {
  Quantity quantity;
  bool has_unit = false;
};

Parsed parse_text(std::string_view text) {
  const std::string_view t = trim(text);
  const std::size_t sign = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  // Demanding a digit or '.' up front keeps from_chars from accepting "inf" and "nan".
  if (t.size() <= sign || !(is_digit(t[sign]) || t[sign] == '.')) fail("missing number", t);
  auto number_span = [&] {
    std::size_t n = 0;
    while (n < t.size() && (is_digit(t[n]) || std::string_view(".eE+-").find(t[n]) != t.npos)) ++n;
    // Appending piecewise sidesteps a GCC 12 -Wrestrict false positive on "'" + string.
    std::string quoted(1, '\'');
    quoted.append(t.substr(0, n));
    quoted += '\'';
    return quoted;
  };
  double number = 0.0;
  const char* first = t.data() + (t[0] == '+' ? 1 : 0);  // from_chars rejects a leading '+'
  const auto [end, ec] = std::from_chars(first, t.data() + t.size(), number);
  if (ec == std::errc::result_out_of_range) fail("number out of range " + number_span(), t);
  if (ec != std::errc()) fail("malformed number " + number_span(), t);
  std::string_view rest = t.substr(static_cast<std::size_t>(end - t.data()));
  // "1.2.3" and "1e5e3": from_chars stops early and the tail must not pass for a unit.
  if (!rest.empty() && (is_digit(rest[0]) || rest[0] == '.' ||
                        ((rest[0] == 'e' || rest[0] == 'E') && rest.size() > 1 &&
                         (is_digit(rest[1]) || rest[1] == '+' || rest[1] == '-'))))
    fail("malformed number " + number_span(), t);
  rest = trim(rest);
  Parsed p;
  if (rest.empty()) {
    p.quantity.value = number;
    return p;
  }
  p.quantity = finish(Parser(rest, t).parse(), number, t);
  p.has_unit = true;
  return p;
}

struct NamedDimension {
  Dimension dim;
  std::string_view name;
  std::string_view unit;
};

// Surface energy and stiffness are both kg s^-2 and torque is energy; a Dimension cannot tell
// them apart, so they share one entry.
constexpr NamedDimension kNamed[] = {
    {dim::none, "dimensionless", "1"},
    {dim::length, "length", "m"},
    {dim::mass, "mass", "kg"},
    {dim::time, "time", "s"},
    {dim::current, "current", "A"},
    {dim::temperature, "temperature", "K"},
    {dim::amount, "amount of substance", "mol"},
    {dim::luminous_intensity, "luminous intensity", "cd"},
    {dim::area, "area", "m^2"},
    {dim::volume, "volume", "m^3"},
    {dim::inverse_length, "inverse length", "m^-1"},
    {dim::frequency, "frequency", "s^-1"},  // not "Hz": also angular velocity
    {dim::velocity, "velocity", "m/s"},
    {dim::acceleration, "acceleration", "m/s^2"},
    {dim::force, "force", "N"},
    {dim::energy, "energy", "J"},
    {dim::power, "power", "W"},
    {dim::pressure, "pressure", "Pa"},
    {dim::surface_energy, "surface energy or stiffness", "N/m"},
    {dim::density, "density", "kg/m^3"},
    {dim::number_density, "number density", "m^-3"},
    {dim::momentum, "momentum", "kg m/s"},
    {dim::moment_of_inertia, "moment of inertia", "kg m^2"},
    {dim::magnetic_moment, "magnetic moment", "A m^2"},
    {dim::magnetic_flux_density, "magnetic flux density", "T"},
    {dim::current_per_length, "current per length", "A/m"},
    {dim::charge, "charge", "C"},
    {dim::voltage, "voltage", "V"},
    {dim::dynamic_viscosity, "dynamic viscosity", "Pa s"},
};

const NamedDimension* find_named(const Dimension& d) {
  for (const NamedDimension& n : kNamed)
    if (n.dim == d) return &n;
  return nullptr;
}

}  // namespace

std::string Dimension::name() const {
  const NamedDimension* n = find_named(*this);
  return n ? std::string(n->name) : std::string();
}

std::string Dimension::describe() const {
  if (dimensionless()) return "a dimensionless number";
  const std::string n = name();
  if (n.empty()) return "a quantity in " + si_unit();
  return (std::string_view("aeiou").find(n[0]) != std::string_view::npos ? "an " : "a ") + n;
}

std::string Dimension::si_unit() const {
  if (const NamedDimension* n = find_named(*this)) return std::string(n->unit);
  static constexpr std::string_view kBase[] = {"m", "kg", "s", "A", "K", "mol", "cd"};
  // Positive powers first, as people write them: "kg m^-1 s^-2", not "m^-1 kg s^-2".
  std::string out;
  for (const bool positive : {true, false}) {
    for (std::size_t i = 0; i < 7; ++i) {
      if (exponents[i] == 0 || (exponents[i] > 0) != positive) continue;
      if (!out.empty()) out += ' ';
      out += kBase[i];
      if (exponents[i] != 1) {
        out += '^';
        out += std::to_string(exponents[i]);
      }
    }
  }
  return out;
}

Quantity parse_unit(std::string_view unit) {
  const std::string_view u = trim(unit);
  if (u.empty()) return Quantity{1.0, dim::none};
  return finish(Parser(u, u).parse(), 1.0L, u);
}

Quantity parse_quantity(std::string_view text) {
  return parse_text(text).quantity;
}

double parse_si(std::string_view text, Dimension expected) {
  const Parsed p = parse_text(text);
  if (p.has_unit && p.quantity.dimension != expected)
    throw UnitError("expected " + expected.describe() + ", got '" + std::string(text) + "' (" +
                    p.quantity.dimension.describe() + ")");
  return p.quantity.value;
}

bool same_unit(std::string_view a, std::string_view b) {
  const Quantity qa = parse_unit(a);
  const Quantity qb = parse_unit(b);
  if (qa.dimension != qb.dimension) return false;
  return std::abs(qa.value - qb.value) <= 1e-12 * std::max(std::abs(qa.value), std::abs(qb.value));
}

bool parse_decimal(std::string_view t, double& out, bool* out_of_range) {
  if (out_of_range) *out_of_range = false;
  const std::size_t sign = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  if (t.size() <= sign || !(is_digit(t[sign]) || t[sign] == '.')) return false;
  // from_chars reads "0x10" as 0 and stops; "0x" and every other tail fail the full-match test.
  const char* first = t.data() + (t[0] == '+' ? 1 : 0);  // from_chars rejects a leading '+'
  double v = 0.0;
  const auto [end, ec] = std::from_chars(first, t.data() + t.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    if (out_of_range) *out_of_range = true;
    return false;
  }
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

}  // namespace maic
