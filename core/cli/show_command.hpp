// `maic show DIR [NODE[.PORT]]`: the outputs in DIR/results.h5 as text, so that a run's key
// numbers can be read without HDF5 tools. Without NODE it lists every node's ports.
#pragma once

#include <string>

namespace maic::cli {

struct ShowOptions {
  std::string dir;
  std::string what;  // "", "node" or "node.port"
  std::size_t rows = 20;
};

int cmd_show(const ShowOptions& opts);

}  // namespace maic::cli
