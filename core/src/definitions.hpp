// The workflow's definitions: the particles it is about and their materials, given once at the
// top of the file (`particles:`, `materials:`) and read by every node whose parameters are bound
// to them (ParamSpec::binds). The core treats them as named records of Values: it knows that a
// particle's `material` field names a record of the `materials` collection and that a record may
// inherit another's fields with `like: <key>`, and nothing of what the fields mean.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "maic/value.hpp"
#include "workflow.hpp"

namespace maic {

// A value found at a binding path, as written (its location: the workflow or a record file).
struct Bound {
  Value value;
  // "particles.host.radius at wf.yaml:5:30": for messages and the provenance.
  std::string origin;
};

// A record file shipped by a library (Library::record_files), made absolute.
struct RecordFileRef {
  std::string collection;
  std::filesystem::path file;
};

class Definitions {
 public:
  Definitions() = default;
  // Loads the record files and checks the definitions against them: a material defined in the
  // workflow and in a file, or in two files, with different values is an error at the second
  // definition; a workflow material's field that no record of its collection has is an error.
  Definitions(const Workflow& wf, const std::vector<RecordFileRef>& files, Diagnostics& diag);

  bool has_particles() const { return particles_.is_map(); }
  bool defines_particle(std::string_view name) const;

  // The value at "<particle>.<field>[.<field>...]" when the workflow defines it, else nullopt.
  // Through a particle's `material` the path continues into the material record (following
  // `like:`); a path that ends at `material` gives the material as a component's material
  // parameter takes it (a key, or the record written out when only the workflow defines it).
  // Throws InputError at the reference for a material key that nothing defines.
  std::optional<Bound> find(std::string_view path) const;

  // A design point's values for definitions' fields (the workflow's `sample:` design,
  // design.hpp), keyed "particles.<name>.<field>" and "materials.<key>.<field>": find() gives
  // them instead of the written ones, and a path that ends at a particle's material gives
  // {like: <key>, <field>: <value>} (or the workflow's record with the field replaced). Null:
  // none. The map must outlive the calls of find() it serves.
  void set_overrides(const std::map<std::string, Value, std::less<>>* o) const { overrides_ = o; }
  // The value of a material key's field as defined (the workflow's materials: section or the
  // record files, through like:), or of a particle's field as written; nullopt if none.
  std::optional<Value> material_field(std::string_view key, std::string_view field) const;
  std::optional<Value> particle_field(std::string_view name, std::string_view field) const;

  // After every node is resolved: errors for particle fields that no node binds, warnings for
  // particles that no node read. `bound_fields`: the first field of every binding path.
  void check_use(const std::set<std::string>& bound_fields, Diagnostics& diag) const;

 private:
  struct FileRecords {
    std::string collection;
    std::filesystem::path file;
    Value records;
  };
  const Value* file_record(std::string_view collection, std::string_view key) const;
  const Value* workflow_record(std::string_view collection, std::string_view key) const;
  std::optional<Value> field_of_key(std::string_view collection, const Value& key,
                                    std::string_view field, int depth) const;
  std::optional<Value> field_of(std::string_view collection, const Value& record,
                                std::string_view field, int depth) const;
  Value expand(std::string_view collection, const Value& reference, int depth) const;
  std::vector<std::string> known_keys(std::string_view collection) const;

  Value particles_, materials_;
  std::vector<FileRecords> files_;
  mutable std::set<std::string, std::less<>> read_;  // particles some binding found
  mutable const std::map<std::string, Value, std::less<>>* overrides_ = nullptr;
  const Value* override_of(std::string_view collection, std::string_view name,
                           std::string_view field) const;
  Value material_with_overrides(const Value& key, Value expanded) const;
};

// Whether two values written by users say the same thing: numbers and quantities ("3.3 GPa",
// "3300 MPa", 3.3e9) by their SI value, to 1e-9 relative; mappings key by key, lists item by
// item; anything else as text.
bool same_value(const Value& a, const Value& b);

}  // namespace maic
