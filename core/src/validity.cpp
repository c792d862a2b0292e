#include "maic/validity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "maic/errors.hpp"

namespace maic {

namespace {

constexpr std::string_view kPrefix = "valid_range:";

std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.17g}", x);
}

std::string short_number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", x);
}

}  // namespace

void set_valid_range(Table& t, std::string_view quantity, const ValidRange& r) {
  t.meta[fmt::format("{}{}", kPrefix, quantity)] =
      fmt::format("{} {} {}; {}", number(r.lo), number(r.hi), r.unit, r.why);
}

std::optional<ValidRange> valid_range(const Table& t, std::string_view quantity) {
  const auto it = t.meta.find(std::string(kPrefix) + std::string(quantity));
  if (it == t.meta.end()) return std::nullopt;
  const std::string& s = it->second;
  const auto semi = s.find(';');
  const std::string head = s.substr(0, semi);
  ValidRange r;
  char* end = nullptr;
  r.lo = std::strtod(head.c_str(), &end);
  const char* p = end;
  r.hi = std::strtod(p, &end);
  if (end == p || end == head.c_str())
    throw Error("table meta " + it->first + " = '" + s + "': expected '<lo> <hi> <unit>; <why>'");
  std::string unit(end);
  const auto b = unit.find_first_not_of(' ');
  r.unit = b == std::string::npos ? "" : unit.substr(b, unit.find_last_not_of(' ') - b + 1);
  if (semi != std::string::npos) {
    r.why = s.substr(semi + 1);
    if (!r.why.empty() && r.why.front() == ' ') r.why.erase(0, 1);
  }
  return r;
}

OutOfRange count_out_of_range(const ValidRange& r, std::span<const double> values) {
  OutOfRange o;
  for (double x : values) {
    if (std::isnan(x)) continue;
    ++o.total;
    if (x < r.lo) {
      ++o.below;
      if (x > 0 && r.lo > 0) o.worst_below = std::max(o.worst_below, r.lo / x);
    } else if (x > r.hi) {
      ++o.above;
      if (r.hi > 0) o.worst_above = std::max(o.worst_above, x / r.hi);
    }
  }
  return o;
}

std::string range_text(const ValidRange& r) {
  return fmt::format("[{}, {}] {}", short_number(r.lo), short_number(r.hi), r.unit);
}

std::string out_of_range_message(std::string_view what, const OutOfRange& o, const ValidRange& r) {
  if (o.outside() == 0) return {};
  std::string m = fmt::format("{} of {} {} outside the valid range {}", o.outside(), o.total, what,
                              range_text(r));
  if (!r.why.empty()) m += " (" + r.why + ")";
  std::string worst;
  if (o.above) worst += fmt::format("{:.3g}x above", o.worst_above);
  if (o.below) worst += (worst.empty() ? "" : ", ") + fmt::format("{:.3g}x below", o.worst_below);
  return m + "; farthest " + worst;
}

}  // namespace maic
