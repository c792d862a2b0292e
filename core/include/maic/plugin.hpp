// The plugin API: what a component declares (parameters, ports, a run function) and what it
// sees while it runs (the RunContext). A plugin library is a shared object exporting one
// extern "C" entry point, defined with MAIC_PLUGIN below.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "maic/errors.hpp"
#include "maic/params.hpp"
#include "maic/table.hpp"
#include "maic/units.hpp"
#include "maic/version.hpp"

namespace maic {

enum class PortKind { Scalar, Table };

struct PortSpec {
  std::string name;
  PortKind kind = PortKind::Table;
  Schema schema;          // Table ports: required columns (an empty schema accepts any table)
  Dimension dimension{};  // Scalar ports
  std::string doc;
  bool is_optional = false;  // inputs only: may be left unwired
  // Inputs only: the component is made to take a swept source's instances joined into one table
  // (statistics over a sweep, a calibration across sizes, a file of every row). Any other input
  // wired to a swept source without `foreach` gets a warning at validate: it computes one answer
  // from the rows of every sweep point, which a reader may take for one point's.
  bool joins_sweep = false;

  // Fluent setters: Port::table(...).optional().joins()
  PortSpec& optional() {
    is_optional = true;
    return *this;
  }
  PortSpec& joins() {
    joins_sweep = true;
    return *this;
  }
};

namespace Port {
PortSpec table(std::string name, Schema schema, std::string doc);
PortSpec any_table(std::string name, std::string doc);
PortSpec scalar(std::string name, Dimension d, std::string doc);
}  // namespace Port

class RunContext;

struct Component {
  std::string name;     // "<library>.<component>", e.g. "impact.rogers_reed"
  std::string version;  // bump when results change: it is part of the cache key
  std::string doc;      // one line
  std::vector<ParamSpec> params;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::function<void(RunContext&)> run;
  // Optional checks across parameters (and of Tree parameters) that run at `maic validate`,
  // before anything runs. Throw InputError at the offending value's location.
  std::function<void(const Params&)> validate;
  // False for components whose result depends on more than their parameters and inputs (they
  // read or write files): they rerun every time. Their outputs are still hashed by content, so
  // unchanged outputs let the nodes downstream reuse the cache.
  bool cacheable = true;
  // For a cacheable component that also reads files named by its parameters (a materials
  // library): the text that must join the cache key, typically those files' contents, so that
  // editing the file reruns the node. Called before each instance runs; may be empty.
  std::function<std::string(const Params&, const std::filesystem::path& workflow_dir)>
      cache_extra{};
  // Optional, for the checks before a run: what the component can state about its outputs from
  // its parameters alone, by output port, as tables that hold only metadata (typically validity
  // ranges, maic/validity.hpp: the particle sizes an MD study will simulate). The advise hooks
  // of the nodes downstream receive them.
  std::function<std::map<std::string, Table>(const Params&)> declare{};
  // Optional: warnings about a run that these parameters, and what the inputs declared (by input
  // port; a swept source's instances joined), already show to be doubtful before it starts — a
  // time step close to its stability bound, a guest far larger than the particles the MD study
  // behind its sticking criterion simulates. `maic validate` and `maic run` print them.
  std::function<std::vector<std::string>(const Params&, const std::map<std::string, Table>&)>
      advise{};
  // True for a component that spreads one instance over several MPI ranks (a domain
  // decomposition: dem_lammps.device). Under `mpirun -np N maic run` each of its instances runs
  // on a group of worker ranks (the node's `ranks:`, default all N - 1 workers): every rank of
  // the group calls run() with the same parameters and inputs and gets the group's communicator
  // from RunContext::mpi_communicator(); only the outputs and warnings of the group's first
  // rank are kept. Such a run is not isolated in a child process as the others are (a child
  // of a forked MPI process cannot use MPI): a crash in it ends the MPI job.
  bool mpi_parallel = false;
};

// A data file of named records a library ships for the workflow's definitions, e.g.
// {"materials", "materials/materials.yaml"}: a material key in the workflow's `particles:`
// section (`host: {material: pmma}`) is looked up in the workflow's own `materials:` section,
// then in these files, so that a component bound to "host.material.youngs_modulus" gets the
// field without knowing where materials live. A record may inherit another's fields with
// `like: <key>`.
struct RecordFile {
  std::string collection;  // the workflow section the records extend: "materials"
  std::string file;        // relative to the directory of the library's module file
};

struct Library {
  std::string name;  // the part before the dot in every component name
  std::string version;
  std::vector<Component> components;
  std::vector<RecordFile> record_files{};
};

// What a component sees while it runs. Implemented by the core.
class RunContext {
 public:
  virtual ~RunContext() = default;

  virtual const Params& params() const = 0;
  double real(std::string_view name) const { return params().real(name); }
  std::int64_t integer(std::string_view name) const { return params().integer(name); }
  bool boolean(std::string_view name) const { return params().boolean(name); }
  const std::string& string(std::string_view name) const { return params().string(name); }
  const Value& value(std::string_view name) const { return params().value(name); }

  virtual bool has_input(std::string_view port) const = 0;
  // Throws maic::Error when the port is unwired or carries the other kind.
  virtual const Table& table(std::string_view port) const = 0;
  virtual const Scalar& scalar(std::string_view port) const = 0;

  virtual void set_output(std::string_view port, Table t) = 0;
  virtual void set_output(std::string_view port, Scalar s) = 0;

  // This instance's seed, derived from the workflow seed, the node name and the sweep index.
  virtual std::uint64_t seed() const = 0;
  // How many threads this instance may use: concurrent instances never oversubscribe the cores.
  virtual int threads() const = 0;
  // Progress of a long run: fraction in [0, 1] and a short message.
  virtual void progress(double fraction, std::string_view message = {}) = 0;
  // True once the user pressed Ctrl-C: return early or throw maic::Cancelled.
  virtual bool cancelled() const = 0;
  // A warning, shown to the user and recorded in the provenance of this node.
  virtual void warn(std::string_view message) = 0;
  // The directory of the workflow file; relative paths in parameters are relative to it.
  virtual const std::filesystem::path& workflow_dir() const = 0;
  // The run's output directory (`maic run -o DIR`): side files a component writes (trajectories,
  // CSV exports) go here. Exists before any component runs.
  virtual const std::filesystem::path& output_dir() const = 0;
  // "node" or "node[3]" for a sweep instance.
  virtual const std::string& instance_name() const = 0;
  // For a Component::mpi_parallel instance: the communicator of the ranks that run it, as the
  // Fortran handle MPI_Comm_c2f gives (MPI_Comm_f2c turns it back; the core's headers carry no
  // MPI type); kNoCommunicator when the core has not started MPI (a plain `maic run`): the
  // component then runs on one process and may start MPI itself. Always kNoCommunicator for
  // other components.
  static constexpr int kNoCommunicator = -1;
  virtual int mpi_communicator() const { return kNoCommunicator; }
};

}  // namespace maic

// ---- the entry point ----------------------------------------------------------------------
// The loader reads abi_version before touching any C++ object, so a library built against
// another core is rejected cleanly.
extern "C" {
struct maic_plugin_header {
  std::uint32_t abi_version;
  const char* core_version;
  const maic::Library* (*library)();
};
}

#define MAIC_PLUGIN_ENTRY_NAME "maic_plugin_entry"

// Use once per plugin library: MAIC_PLUGIN(make_library) where make_library() returns a
// maic::Library.
#define MAIC_PLUGIN(factory)                                                             \
  extern "C" __attribute__((visibility("default"))) const maic_plugin_header*            \
  maic_plugin_entry() {                                                                  \
    static const maic_plugin_header header{MAIC_ABI_VERSION, MAIC_VERSION_STRING,        \
                                           +[]() -> const maic::Library* {               \
                                             static const maic::Library lib = factory(); \
                                             return &lib;                                \
                                           }};                                           \
    return &header;                                                                      \
  }
