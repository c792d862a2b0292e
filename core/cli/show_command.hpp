// `maic show DIR [NODE[.PORT]]`: the outputs in DIR/results.h5 as text, so that a run's key
// numbers can be read without HDF5 tools. Without NODE it lists every node's ports.
#pragma once

#include <string>
#include <vector>

namespace maic::cli {

struct ShowOptions {
  std::string dir;
  std::vector<std::string> what;  // each "node" or "node.port"; none: list every port
  std::size_t rows = 20;
  bool csv = false;  // tables as CSV, every row (header name[unit])
};

int cmd_show(const ShowOptions& opts);

}  // namespace maic::cli
