#include "plugin/materials.hpp"

#include "maic/suggest.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>

#include "maic/units.hpp"
#include "maic/yaml.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {
namespace fs = std::filesystem;

namespace {

struct FieldRule {
  std::string_view name;
  Dimension dimension;
  const char* unit;  // SI, as shown in messages ("" for a pure number)
  double min, max;
  bool min_exclusive, max_exclusive;
  double Material::*member;
};

constexpr double kInf = INFINITY;

// The allowed range of each field (SI).
const std::array<FieldRule, 7> kRules = {{
    {"density", dim::density, "kg/m^3", 0, kInf, true, false, &Material::density},
    {"youngs_modulus", dim::pressure, "Pa", 0, kInf, true, false, &Material::youngs_modulus},
    {"poisson_ratio", dim::none, "", -1, 0.5, true, false, &Material::poisson_ratio},
    {"yield_stress", dim::pressure, "Pa", 0, kInf, true, false, &Material::yield_stress},
    {"surface_energy_dispersive", dim::surface_energy, "J/m^2", 0, kInf, false, false,
     &Material::surface_energy_dispersive},
    {"surface_energy_polar", dim::surface_energy, "J/m^2", 0, kInf, false, false,
     &Material::surface_energy_polar},
    {"hamaker", dim::energy, "J", 0, kInf, false, false, &Material::hamaker},
}};

const FieldRule* rule_for(std::string_view name) {
  for (const auto& r : kRules)
    if (r.name == name) return &r;
  return nullptr;
}

std::string range_text(const FieldRule& r) {
  const std::string unit = r.unit;
  return std::string(r.min_exclusive ? "(" : "[") + format_g(r.min) + ", " +
         (std::isinf(r.max) ? "inf" : format_g(r.max)) +
         (r.max_exclusive || std::isinf(r.max) ? ")" : "]") + (unit.empty() ? "" : " " + unit);
}

std::string field_list() {
  return join(kMaterialFields);
}

// One field's value in SI, checked against its range. `prefix` names where it belongs
// ("guest: " or "material 'pmma': ").
double parse_field(const Value& v, const FieldRule& r, const std::string& prefix) {
  double x = 0;
  try {
    x = v.as_si(r.dimension);
  } catch (const InputError& e) {
    throw InputError(e.where, prefix + std::string(r.name) + ": " + e.message);
  }
  const bool above_min = r.min_exclusive ? x > r.min : x >= r.min;
  const bool below_max = r.max_exclusive ? x < r.max : x <= r.max;
  if (!std::isfinite(x) || !above_min || !below_max) {
    const std::string unit = r.unit;
    std::string shown = v.brief();
    if (v.is_string() && !unit.empty())
      shown = std::string(1, '\'') + shown + "' (= " + format_g(x) + " " + unit + ")";
    throw InputError(v.where(), prefix + std::string(r.name) + ": " + shown +
                                    " is outside the allowed range " + range_text(r));
  }
  return x;
}

// `doc` must be text and `sources` a map from field names to text.
void check_doc_and_sources(const Value& map, const std::string& prefix) {
  if (const Value* doc = map.find("doc"); doc && !doc->is_string())
    throw InputError(doc->where(),
                     prefix + "doc: expected text, got " + std::string(kind_name(doc->kind())));
  const Value* sources = map.find("sources");
  if (!sources) return;
  if (!sources->is_map())
    throw InputError(sources->where(), prefix +
                                           "sources: expected a mapping field -> citation, got " +
                                           std::string(kind_name(sources->kind())));
  const std::vector<std::string> fields(kMaterialFields.begin(), kMaterialFields.end());
  for (const auto& [k, s] : sources->as_map()) {
    if (!rule_for(k))
      throw InputError(s.key_where(), prefix + "sources: unknown field '" + k + "'" +
                                          did_you_mean(k, fields) + "; fields: " + field_list());
    if (!s.is_string() && !s.is_number())
      throw InputError(s.where(), prefix + "sources: " + k + ": expected a citation (text)");
  }
}

// Keys of a material map that are neither fields nor one of `extra`.
void check_keys(const Value& map, const std::vector<std::string>& extra,
                const std::string& prefix) {
  std::vector<std::string> allowed(kMaterialFields.begin(), kMaterialFields.end());
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  for (const auto& [k, v] : map.as_map()) {
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    throw InputError(v.key_where(), prefix + "unknown field '" + k + "'" +
                                        did_you_mean(k, allowed) + "; allowed: " + join(allowed));
  }
}

// Sets the fields present in `map`; returns the names of those missing.
std::vector<std::string> read_fields(const Value& map, Material& m, const std::string& prefix) {
  std::vector<std::string> missing;
  for (const auto& r : kRules) {
    if (const Value* v = map.find(r.name)) {
      m.*(r.member) = parse_field(*v, r, prefix);
    } else {
      missing.emplace_back(r.name);
    }
  }
  return missing;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", '" : "'") + names[i] + "'";
  return s;
}

}  // namespace

MaterialLibrary MaterialLibrary::load(const fs::path& file) {
  MaterialLibrary lib;
  lib.file_ = file;
  const Value doc = load_yaml_file(file);
  if (!doc.is_map() || doc.as_map().empty()) {
    const Location at = doc.where().known() ? doc.where() : Location{file.string()};
    throw InputError(at, "materials file: expected a mapping from material keys to materials");
  }
  for (const auto& [key, entry] : doc.as_map()) {
    const std::string prefix = "material '" + key + "': ";
    if (!entry.is_map())
      throw InputError(entry.where(), prefix + "expected a mapping of " + field_list() +
                                          " (and doc, sources), got " +
                                          std::string(kind_name(entry.kind())));
    check_keys(entry, {"doc", "sources"}, prefix);
    check_doc_and_sources(entry, prefix);
    Material m;
    m.name = key;
    const auto missing = read_fields(entry, m, prefix);
    if (!missing.empty())
      throw InputError(entry.key_where(), prefix + "missing " + quoted_list(missing) +
                                              "; a material needs " + field_list());
    lib.materials_.push_back(std::move(m));
  }
  return lib;
}

const Material* MaterialLibrary::find(std::string_view key) const {
  for (const auto& m : materials_)
    if (m.name == key) return &m;
  return nullptr;
}

std::vector<std::string> MaterialLibrary::keys_nearest_to(std::string_view name) const {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& m : materials_) scored.emplace_back(edit_distance(name, m.name), m.name);
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (auto& [d, k] : scored) out.push_back(std::move(k));
  return out;
}

fs::path shipped_materials_file() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&shipped_materials_file), &info) == 0 || !info.dli_fname)
    throw Error("impact: cannot locate the impact module (dladdr failed)");
  return fs::path(info.dli_fname).parent_path() / "materials" / "materials.yaml";
}

std::optional<fs::path> workflow_dir_of(const Params& params) {
  const std::string& file = params.value("materials").where().file;
  if (file.empty() || file.front() == '<') return std::nullopt;
  return fs::path(file).parent_path();
}

std::optional<fs::path> materials_file(const Params& params,
                                       const std::optional<fs::path>& workflow_dir) {
  const std::string& name = params.string("materials");
  if (name.empty()) return shipped_materials_file();
  const fs::path p(name);
  if (p.is_absolute()) return p;
  if (!workflow_dir) return std::nullopt;
  return (*workflow_dir / p).lexically_normal();
}

Material resolve_material(const Value& v, std::string_view param, const MaterialLibrary& lib) {
  const std::string prefix = std::string(param) + ": ";
  auto by_key = [&](const Value& key) -> const Material& {
    const std::string& name = key.as_string();
    if (const Material* m = lib.find(name)) return *m;
    throw InputError(key.where(),
                     prefix + "unknown material '" + name + "'; known (nearest first): " +
                         join(lib.keys_nearest_to(name)) + " (from " + lib.file().string() + ")");
  };
  if (v.is_string()) return by_key(v);
  if (!v.is_map())
    throw InputError(v.where(), prefix +
                                    "expected a material key, {like: <key>, <field>: <value>, "
                                    "...} or a full definition (" +
                                    field_list() + "); got " + std::string(kind_name(v.kind())));
  check_keys(v, {"like", "doc", "sources"}, prefix);
  check_doc_and_sources(v, prefix);
  if (const Value* like = v.find("like")) {
    if (!like->is_string())
      throw InputError(like->where(), prefix + "like: expected a material key, got " +
                                          std::string(kind_name(like->kind())));
    Material m = by_key(*like);
    const auto missing = read_fields(v, m, prefix);
    if (missing.size() < kRules.size()) m.name += " (modified)";
    return m;
  }
  Material m;
  m.name = "inline";
  const auto missing = read_fields(v, m, prefix);
  if (!missing.empty())
    throw InputError(v.where(), prefix + "inline material lacks " + quoted_list(missing) +
                                    "; give every field (" + field_list() +
                                    ") or start from a known material with like: <key>");
  return m;
}

}  // namespace maic::impact_plugin
