// Reading and writing core data in HDF5. Layout, shared by results.h5 and cache entries:
//  - a Table is a group with attribute kind="table", attribute columns (the column names in
//    order, one string), one 1-d dataset per column with a `unit` attribute, and one string
//    attribute "meta:<key>" per metadata entry;
//  - a Scalar of a cache entry is a 0-d float64 dataset with attribute kind="scalar" and a
//    `unit` attribute; results.h5 (format 2) holds its scalars as rows of the table /outputs
//    instead, which lists every output (docs/writing-workflows.md, "results.h5").
// Files are written deterministically (no object timestamps), so identical data gives
// identical datasets, and always to a temporary name renamed into place when complete.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "maic/table.hpp"
#include "maic/value.hpp"

namespace maic::h5 {

// Port name -> datum, in a fixed order.
using DatumMap = std::map<std::string, Datum>;

// One instance that was run or taken from the cache: a row of /provenance/instances.
struct InstanceRecord {
  int index = 0;  // its place among the node's instances (the sweep point)
  std::uint64_t seed = 0;
  std::string cache_key;
  int rank = -1;  // under MPI: the rank that ran it (-1: from the cache)
};

// One node's provenance: a row of /provenance/nodes, and its rows of /provenance/instances,
// warnings, params and sweep (provenance_tables.hpp).
struct NodeRecord {
  std::string node;
  std::string component;
  std::string component_version;
  std::string library_path;
  std::string library_version;
  std::string library_hash;
  std::string status;  // "ran", "reused", "failed", "skipped", "cancelled"
  std::string error;   // when failed
  std::vector<std::string> warnings;
  std::vector<InstanceRecord> runs;  // the instances run or taken from the cache, in order
  int instances = 1;
  // Of them, the ones run or taken from the cache: a design's repeated points are not (design.hpp)
  int distinct_instances = 1;
  int threads = 1;
  int ranks = 1;  // MPI ranks per instance (executor.hpp node_ranks)
  double wall_seconds = 0.0;
  // Resolved SI parameters of instance 0 (sweep values are in the output tables), each a row of
  // /provenance/params: reals with their unit, integers, booleans, strings; Tree values as their
  // canonical text.
  std::vector<std::pair<std::string, Value>> params;
  std::map<std::string, std::string> param_units;  // name -> SI unit for Real params
  // Parameters bound to the workflow's definitions and left out of the node: where the value
  // came from ("particles.host.radius at wf.yaml:5:30"), the params table's `from` column.
  std::map<std::string, std::string> param_origins;
  std::vector<std::pair<std::string, Value>> sweep;  // swept name -> its SI value per instance
  // Units of the swept reals, when they differ from param_units: a sweep inherited through
  // foreach is a parameter of the upstream component.
  std::map<std::string, std::string> sweep_units;
  std::string foreach;  // the node whose instances this one follows (empty: none)
  // The inputs that took a swept node's instances joined into one table, each as
  // "<port> <- <node>.<port> (<n> instances)"; written as the column `joined`, "; "-separated
  // (empty: none), so that a reader can tell one answer over a sweep from one sweep point's.
  std::vector<std::string> joined;
};

struct RunRecord {
  std::string workflow_text;  // verbatim
  std::string workflow_path;
  std::string workflow_name;
  std::string core_version;
  std::string git_commit;  // empty when unknown
  std::string host;
  std::string start_time;  // ISO 8601 UTC
  std::string end_time;
  std::string command_line;
  std::string status;  // "ok", "failed", "cancelled"
  std::uint64_t seed = 0;
  int jobs = 1;
  int threads = 1;
  std::string mpi_layout;  // empty unless run under MPI
  std::vector<NodeRecord> nodes;
};

// Writes DIR/results.h5 (format 2) via a temporary file: the index /outputs (every output, a
// scalar's value in its row), the tables /nodes/<node>/<port> and /provenance.
// before_provenance, when given, runs after /nodes is written and before `run` is read: the
// executor completes the record there (the cache writer's failures) while HDF5 writes the
// outputs.
void write_results(const std::filesystem::path& file,
                   const std::map<std::string, DatumMap>& outputs, const RunRecord& run,
                   const std::function<void()>& before_provenance = {});

// A cache entry: the outputs of one node instance at the file's root, plus a `key` attribute.
void write_entry(const std::filesystem::path& file, const DatumMap& outputs,
                 const std::string& key);
// Throws maic::Error when the file is missing, unreadable or its key differs.
DatumMap read_entry(const std::filesystem::path& file, const std::string& key);

// Reads every output of one node of a results file (for tests and `maic show`), of format 2 or
// of format 1 (maic before 2026-12-21: /nodes/<node>/<port> only); a node with no outputs in
// the file (not finished, not a node of the run) is a maic::Error. The file is checked against its
// checksum first (seal.hpp): a damaged file is a maic::Error, as is a format newer than 2.
DatumMap read_node(const std::filesystem::path& results, const std::string& node);
// Every node's data, node name -> port -> datum, the file checked once.
std::map<std::string, DatumMap> read_nodes(const std::filesystem::path& results);

}  // namespace maic::h5
