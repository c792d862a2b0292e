#include "definitions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "maic/suggest.hpp"
#include "maic/units.hpp"
#include "maic/yaml.hpp"

namespace maic {

namespace {

// The one link between the two sections: a particle's `material` field names a record of the
// `materials` collection.
constexpr std::string_view kReferenceField = "material";
constexpr std::string_view kMaterials = "materials";
// Keys of a record that are not fields: inheritance and notes for the reader.
constexpr std::string_view kLike = "like";
bool is_note(std::string_view k) {
  return k == "doc" || k == "sources";
}
// Deeper `like` chains than this are taken for a cycle.
constexpr int kMaxDepth = 32;

std::vector<std::string> split(std::string_view path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    out.emplace_back(path.substr(start, dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return out;
}

// A number, or a quantity string, in SI; `bare` when it carried no unit.
std::optional<Quantity> as_quantity(const Value& v, bool& bare) {
  bare = v.is_number();
  if (v.is_number()) return Quantity{v.as_real(), {}};
  if (!v.is_string()) return std::nullopt;
  try {
    const std::string& s = v.as_string();
    bare = s.find_first_not_of("0123456789+-.eE ") == std::string::npos;
    return parse_quantity(s);
  } catch (const Error&) {
    return std::nullopt;
  }
}

bool close(double a, double b) {
  return a == b || std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
}

// A map with `key` set to `v`: replaced in place, or appended.
void put(Value::Map& m, const std::string& key, const Value& v) {
  for (auto& [k, old] : m)
    if (k == key) {
      old = v;
      return;
    }
  m.emplace_back(key, v);
}

}  // namespace

bool same_value(const Value& a, const Value& b) {
  if (a.is_map() && b.is_map()) {
    if (a.as_map().size() != b.as_map().size()) return false;
    for (const auto& [k, v] : a.as_map()) {
      const Value* w = b.find(k);
      if (!w || !same_value(v, *w)) return false;
    }
    return true;
  }
  if (a.is_list() && b.is_list()) {
    const auto &x = a.as_list(), &y = b.as_list();
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!same_value(x[i], y[i])) return false;
    return true;
  }
  bool bare_a = false, bare_b = false;
  const auto qa = as_quantity(a, bare_a), qb = as_quantity(b, bare_b);
  if (qa && qb) {
    // A bare number is SI of whatever dimension is expected, as for a parameter.
    if (!bare_a && !bare_b && qa->dimension != qb->dimension) return false;
    return close(qa->value, qb->value);
  }
  return a.canonical() == b.canonical();
}

Definitions::Definitions(const Workflow& wf, const std::vector<RecordFileRef>& files,
                         Diagnostics& diag)
    : particles_(wf.particles), materials_(wf.materials) {
  if (!particles_.is_map() && !materials_.is_map()) return;  // nothing to resolve: load nothing
  for (const auto& f : files) {
    try {
      Value records = load_yaml_file(f.file);
      if (!records.is_map()) {
        diag.error(Location{f.file.string()},
                   fmt::format("record file of '{}': expected a mapping from keys to records",
                               f.collection));
        continue;
      }
      // One key, one definition: the same key in two files must say the same thing.
      for (const auto& [key, rec] : records.as_map())
        if (const Value* earlier = file_record(f.collection, key);
            earlier && !same_value(*earlier, rec))
          diag.error(rec.key_where(),
                     fmt::format("{} '{}' is defined twice with different values: here and at {}",
                                 f.collection, key, earlier->where().str()));
      files_.push_back(FileRecords{f.collection, f.file, std::move(records)});
    } catch (const InputError& e) {
      diag.errors.push_back(e);
    }
  }
  if (!materials_.is_map()) return;
  // The fields a material may have: those the shipped records use (no check without any).
  std::vector<std::string> fields;
  for (const auto& f : files_)
    if (f.collection == kMaterials)
      for (const auto& [_, rec] : f.records.as_map())
        if (rec.is_map())
          for (const auto& [k, __] : rec.as_map())
            if (!is_note(k) && k != kLike &&
                std::find(fields.begin(), fields.end(), k) == fields.end())
              fields.push_back(k);
  for (const auto& [key, rec] : materials_.as_map()) {
    if (!rec.is_map()) continue;  // reported by load_workflow
    const Value* shipped = file_record(kMaterials, key);
    for (const auto& [k, v] : rec.as_map()) {
      if (k == kLike) {
        if (!v.is_string())
          diag.error(v.where(), fmt::format("materials.{}.like: expected a material key, got {}",
                                            key, v.brief()));
        else if (shipped)
          diag.error(v.where(),
                     fmt::format("materials.{}: '{}' is already defined at {}; a material is "
                                 "defined once: give the variant a name of its own",
                                 key, key, shipped->where().str()));
        continue;
      }
      if (is_note(k)) continue;
      if (!fields.empty() && std::find(fields.begin(), fields.end(), k) == fields.end()) {
        diag.error(v.key_where(), fmt::format("materials.{}: unknown field '{}'{}; fields: {}", key,
                                              k, did_you_mean(k, fields), fmt::join(fields, ", ")));
        continue;
      }
      // Restating a shipped material is harmless; changing it under the same name is not.
      if (shipped)
        if (const Value* theirs = shipped->find(k); theirs && !same_value(v, *theirs))
          diag.error(v.where(),
                     fmt::format("materials.{}.{}: '{}' differs from the definition of '{}' at "
                                 "{} ('{}'): a material is defined once; name the variant, e.g. "
                                 "'{}_2: {{like: {}, {}: {}}}'",
                                 key, k, v.brief(), key, theirs->where().str(), theirs->brief(),
                                 key, key, k, v.brief()));
    }
  }
}

bool Definitions::defines_particle(std::string_view name) const {
  return particles_.is_map() && particles_.find(name) != nullptr;
}

const Value* Definitions::file_record(std::string_view collection, std::string_view key) const {
  for (const auto& f : files_)
    if (f.collection == collection)
      if (const Value* r = f.records.find(key)) return r;
  return nullptr;
}

const Value* Definitions::workflow_record(std::string_view collection, std::string_view key) const {
  return collection == kMaterials ? materials_.find(key) : nullptr;
}

std::vector<std::string> Definitions::known_keys(std::string_view collection) const {
  std::vector<std::string> keys;
  auto add = [&](const Value& m) {
    if (m.is_map())
      for (const auto& [k, _] : m.as_map())
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  if (collection == kMaterials) add(materials_);
  for (const auto& f : files_)
    if (f.collection == collection) add(f.records);
  return keys;
}

// The field of the record a key names: the workflow's record first (a restatement may give only
// some fields), then the files'; each following `like`.
std::optional<Value> Definitions::field_of_key(std::string_view collection, const Value& key,
                                               std::string_view field, int depth) const {
  if (depth > kMaxDepth)
    throw InputError(key.where(), fmt::format("like: '{}' inherits from itself (a cycle of "
                                              "'like' references)",
                                              key.brief()));
  const std::string& name = key.as_string();
  const Value* mine = workflow_record(collection, name);
  const Value* shipped = file_record(collection, name);
  if (!mine && !shipped) {
    const auto keys = known_keys(collection);
    throw InputError(
        key.where(),
        fmt::format("unknown material '{}'{}; known: {}", name, did_you_mean(name, keys),
                    keys.empty() ? "none (no plugin of this workflow ships a materials library: "
                                   "define it in the workflow's materials: section)"
                                 : fmt::format("{}", fmt::join(keys, ", "))));
  }
  for (const Value* r : {mine, shipped})
    if (r && r->is_map())
      if (auto v = field_of(collection, *r, field, depth)) return v;
  return std::nullopt;
}

std::optional<Value> Definitions::field_of(std::string_view collection, const Value& record,
                                           std::string_view field, int depth) const {
  if (const Value* v = record.find(field)) return *v;
  if (const Value* like = record.find(kLike); like && like->is_string())
    return field_of_key(collection, *like, field, depth + 1);
  return std::nullopt;
}

// A material reference as a component's material parameter takes it: a key a record file
// defines stays a key; a record only the workflow defines is written out (its `like` chain
// followed down to a shipped key), as the user would have written it inline in the node.
Value Definitions::expand(std::string_view collection, const Value& reference, int depth) const {
  if (depth > kMaxDepth) throw InputError(reference.where(), "like: a cycle of 'like' references");
  if (reference.is_string()) {
    const std::string& name = reference.as_string();
    if (file_record(collection, name)) return reference;
    const Value* mine = workflow_record(collection, name);
    if (!mine) {
      if (files_.empty()) return reference;  // no library to check against: the plugin will
      field_of_key(collection, reference, "", depth);  // throws the unknown-key error
      return reference;
    }
    return expand(collection, *mine, depth + 1);
  }
  if (!reference.is_map()) return reference;
  const Value* like = reference.find(kLike);
  if (!like || !like->is_string() || file_record(collection, like->as_string()) ||
      !workflow_record(collection, like->as_string()))
    return reference;
  Value base = expand(collection, *workflow_record(collection, like->as_string()), depth + 1);
  Value::Map out = base.is_map() ? base.as_map() : Value::Map{{std::string(kLike), base}};
  for (const auto& [k, v] : reference.as_map())
    if (k != kLike) put(out, k, v);
  return Value(std::move(out), reference.where());
}

const Value* Definitions::override_of(std::string_view collection, std::string_view name,
                                      std::string_view field) const {
  if (!overrides_) return nullptr;
  auto it = overrides_->find(fmt::format("{}.{}.{}", collection, name, field));
  return it == overrides_->end() ? nullptr : &it->second;
}

// The material a particle names, as a component's material parameter takes it, with the design
// point's fields: {like: <key>, <field>: <value>} for a record of the files, the workflow's
// record with the fields replaced otherwise.
Value Definitions::material_with_overrides(const Value& key, Value expanded) const {
  if (!overrides_ || !key.is_string()) return expanded;
  const std::string prefix = fmt::format("{}.{}.", kMaterials, key.as_string());
  Value::Map fields;
  for (auto it = overrides_->lower_bound(prefix);
       it != overrides_->end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it)
    fields.emplace_back(it->first.substr(prefix.size()), it->second);
  if (fields.empty()) return expanded;
  Value::Map out = expanded.is_map() ? expanded.as_map() : Value::Map{{std::string(kLike), key}};
  for (const auto& [k, v] : fields) put(out, k, v);
  return Value(std::move(out), key.where());
}

std::optional<Value> Definitions::material_field(std::string_view key,
                                                 std::string_view field) const {
  try {
    return field_of_key(kMaterials, Value(std::string(key)), field, 0);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::optional<Value> Definitions::particle_field(std::string_view name,
                                                 std::string_view field) const {
  const Value* particle = particles_.is_map() ? particles_.find(name) : nullptr;
  const Value* v = particle && particle->is_map() ? particle->find(field) : nullptr;
  return v ? std::optional<Value>(*v) : std::nullopt;
}

std::optional<Bound> Definitions::find(std::string_view path) const {
  const std::vector<std::string> seg = split(path);
  if (seg.size() < 2 || !particles_.is_map()) return std::nullopt;
  const Value* particle = particles_.find(seg[0]);
  if (!particle || !particle->is_map()) return std::nullopt;
  read_.insert(seg[0]);
  std::string origin = "particles." + seg[0];
  Value record = *particle;
  std::string collection;  // empty: a particle (no `like`); else the record's collection
  for (std::size_t i = 1; i < seg.size(); ++i) {
    std::optional<Value> v =
        collection.empty()
            ? (record.find(seg[i]) ? std::optional<Value>(*record.find(seg[i])) : std::nullopt)
            : field_of(collection, record, seg[i], 0);
    if (!v) return std::nullopt;
    origin += "." + seg[i];
    const bool last = i + 1 == seg.size();
    if (i == 1 && last)
      if (const Value* o = override_of("particles", seg[0], seg[1]))
        return Bound{*o, origin + " (the sample design's point)"};
    if (collection.empty() && seg[i] == kReferenceField) {
      if (last)
        return Bound{material_with_overrides(*v, expand(kMaterials, *v, 0)),
                     origin + " at " + v->where().str()};
      // Into the material: its key (or inline record) names the record to read on from.
      if (v->is_string()) {
        origin += " (" + v->as_string() + ")";
        const std::string rest = seg[i + 1];
        if (i + 2 == seg.size())
          if (const Value* o = override_of(kMaterials, v->as_string(), rest))
            return Bound{*o, origin + "." + rest + " (the sample design's point)"};
        auto field = field_of_key(kMaterials, *v, rest, 0);
        if (!field) return std::nullopt;
        if (i + 2 == seg.size())
          return Bound{*field, origin + "." + rest + " at " + field->where().str()};
        record = *field;
        origin += "." + rest;
        ++i;
        collection.clear();
        continue;
      }
      if (!v->is_map()) return std::nullopt;
      record = *v;
      collection = kMaterials;
      continue;
    }
    if (last) return Bound{*v, origin + " at " + v->where().str()};
    if (!v->is_map()) return std::nullopt;
    record = *v;
    collection.clear();
  }
  return std::nullopt;
}

void Definitions::check_use(const std::set<std::string>& bound_fields, Diagnostics& diag) const {
  if (!particles_.is_map()) return;
  const std::vector<std::string> fields(bound_fields.begin(), bound_fields.end());
  std::vector<std::string> read(read_.begin(), read_.end());
  for (const auto& [name, rec] : particles_.as_map()) {
    if (!rec.is_map()) continue;
    for (const auto& [k, v] : rec.as_map()) {
      if (k == "doc" || bound_fields.count(k)) continue;
      diag.error(v.key_where(),
                 fmt::format("particles.{}: no node of this workflow reads '{}'{}; fields read: {}",
                             name, k, did_you_mean(k, fields),
                             fields.empty() ? std::string("none")
                                            : fmt::format("{}", fmt::join(fields, ", "))));
    }
    if (!read_.count(name))
      diag.warning(rec.key_where(), fmt::format("particles.{} is not read by any node{}", name,
                                                read.empty() ? std::string()
                                                             : fmt::format(" (particles read: {})",
                                                                           fmt::join(read, ", "))));
  }
}

}  // namespace maic
