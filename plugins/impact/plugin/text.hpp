// Small text helpers for messages and table metadata (the plugin does not link fmt).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "maic/format.hpp"

namespace maic::impact_plugin {

// Items joined by a separator.
template <class Range>
std::string join(const Range& items, std::string_view sep = ", ") {
  std::string s;
  bool first = true;
  for (const auto& item : items) {
    if (!first) s += sep;
    s += std::string_view(item);
    first = false;
  }
  return s;
}

}  // namespace maic::impact_plugin
