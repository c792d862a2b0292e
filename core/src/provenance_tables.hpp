// The provenance of a run's nodes as a few tables under /provenance, one row per node, instance,
// warning, parameter or swept value, instead of a group of attributes and datasets per node: the
// HDF5 objects of results.h5 no longer grow with the number of nodes (a 1000-node workflow
// wrote 20 objects a node, most of its per-node cost). Each table is a group in the same form
// as an output table (attribute `columns`, one 1-d dataset per column with a `unit`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "hdf5_store.hpp"

namespace maic::h5 {

struct ProvColumn {
  std::string name;
  std::string unit;  // SI unit; "1" for a number without one; "" for text
  std::variant<std::vector<std::string>, std::vector<std::int64_t>, std::vector<std::uint64_t>,
               std::vector<double>>
      data;
};

struct ProvTable {
  std::string name;  // /provenance/<name>
  std::vector<ProvColumn> columns;
};

// nodes, instances, warnings, params and sweep (docs/writing-workflows.md, "results.h5").
// `mpi`: the instances table has an mpi_rank column.
std::vector<ProvTable> provenance_tables(const std::vector<NodeRecord>& nodes, bool mpi);

// A run's /provenance as the file holds it, for readers that do not know the layout (the Python
// module): its attributes, the workflow text and every table, columns in their stored types
// (seeds stay uint64).
struct Provenance {
  using Attr = std::variant<std::string, std::int64_t, std::uint64_t, double>;
  std::map<std::string, Attr> attrs;
  std::string workflow;
  std::vector<ProvTable> tables;  // in HDF5's name order
};

// Reads /provenance of a results file, checked against its checksum first; maic::Error naming
// the file when it is missing, damaged or malformed.
Provenance read_provenance(const std::filesystem::path& results);

}  // namespace maic::h5
