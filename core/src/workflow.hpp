// The workflow file as written: parsed from YAML, with the location of every item, before any
// plugin is consulted. Format version 1 is documented in docs/writing-workflows.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/value.hpp"

namespace maic {

inline constexpr int kWorkflowFormat = 1;

struct InputDecl {
  std::string port;         // the consuming node's input port
  std::string source_node;  // from "node.port"
  std::string source_port;
  Location where;
};

struct NodeDecl {
  std::string name;
  Location where;
  std::string plugin;  // "library.component"
  Location plugin_where;
  Value::Map params;    // as written, with locations
  Value::Map sweep;     // parameter -> list of values
  Value sample;         // the `sample:` design (sampling.hpp); null when absent
  std::string foreach;  // run once per instance of this node (empty: not)
  Location foreach_where;
  // `ranks:` of an MPI-parallel component (Component::mpi_parallel): the worker ranks each
  // instance runs on under mpirun; 0 when absent (then all the workers).
  int ranks = 0;
  Location ranks_where;
  std::vector<InputDecl> inputs;
};

struct Workflow {
  std::filesystem::path file;  // absolute
  std::string text;            // verbatim
  std::string name;
  std::uint64_t seed = 0;
  std::vector<std::filesystem::path> plugin_path;  // absolute (relative ones are to the file)
  Location plugin_path_where;
  std::vector<NodeDecl> nodes;
  // The definitions nodes bind to (docs/writing-workflows.md, "Particles and materials"):
  // `particles:` maps particle names to records of fields, `materials:` material keys to
  // records; each a Map as written, or null when the section is absent.
  Value particles;
  Value materials;
  // The workflow's `sample:` design over parameters of several nodes and over definitions'
  // fields (design.hpp); null when absent.
  Value sample;
  std::filesystem::path dir() const { return file.parent_path(); }
};

// Collects errors so that one pass reports all of them, compiler-style.
struct Diagnostics {
  std::vector<InputError> errors;
  std::vector<InputError> warnings;
  void error(Location at, std::string message) { errors.emplace_back(std::move(at), message); }
  void warning(Location at, std::string message) { warnings.emplace_back(std::move(at), message); }
  bool ok() const { return errors.empty(); }
};

// Converts YAML text into a Value tree; plain scalars become bool/int/real/null where they read
// as such, quoted ones stay strings. Throws InputError on a syntax error.
Value parse_yaml(const std::string& text, const std::string& file_label);

// Reads and checks the structure of a workflow file (keys, version, node shape). Structural
// errors go to `diag`; a YAML syntax error or an unreadable file throws InputError.
Workflow load_workflow(const std::filesystem::path& file, Diagnostics& diag);

}  // namespace maic
