// Numbers as text, one way for the whole code: "%.<digits>g" (1e-09, 0.216207, inf, nan).
// format_short for messages (4 significant digits), format_g for tables' notes and metadata a
// person reads (6), format_exact for metadata another component parses back (the shortest text
// that reads back to the same double: 0.1, 1e-07, 0.30000000000000004).
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace maic {

inline std::string format_g(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

inline std::string format_short(double x) {
  return format_g(x, 4);
}

inline std::string format_exact(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // the shortest round trip
  return std::string(buf, r.ptr);
}

}  // namespace maic
