#include "plugins_command.hpp"

#include <fmt/format.h>

#include "maic/suggest.hpp"
#include "registry.hpp"

namespace maic::cli {

std::string param_unit(const ParamSpec& p) {
  return p.quantity_unit.empty() ? p.dimension.si_unit() : p.quantity_unit;
}

std::string param_default_text(const ParamSpec& p) {
  if (!p.default_value) {
    if (!p.required_when_param.empty())
      return fmt::format("(required when {} is {})", p.required_when_param,
                         fmt::join(p.required_when_words, " or "));
    return p.is_optional ? "(optional)" : "(required)";
  }
  const Value& v = *p.default_value;
  if (v.is_null()) return "(none)";
  if (v.is_string() && p.type != ParamType::Real) return v.as_string();
  if (p.type == ParamType::Real) {
    if (v.is_string()) return v.as_string();
    const std::string u = param_unit(p);
    return u == "1" ? fmt::format("{:g}", v.as_real()) : fmt::format("{:g} {}", v.as_real(), u);
  }
  return v.brief();
}

namespace {

std::string structure_text(const ParamSpec& p) {
  switch (p.shape) {
    case Shape::Record:
      return "record";
    case Shape::List: {
      const ParamSpec& item = p.item.front();
      if (p.length == 3 && item.type == ParamType::Real)
        return item.dimension.dimensionless() ? "[x, y, z]"
                                              : fmt::format("[x, y, z] [{}]", param_unit(item));
      return item.shape == Shape::Record ? "list of records" : "list of " + param_type_text(item);
    }
    case Shape::Map:
      return "map name: " + (p.item.front().shape == Shape::Record
                                 ? std::string("record")
                                 : param_type_text(p.item.front()));
    case Shape::Any:
      break;
  }
  return "structure";
}

}  // namespace

std::string param_type_text(const ParamSpec& p) {
  switch (p.type) {
    case ParamType::Real: {
      if (!p.quantity_name.empty()) return fmt::format("{} [{}]", p.quantity_name, param_unit(p));
      if (p.dimension.dimensionless()) return "number";
      const std::string name = p.dimension.name();
      return fmt::format("{} [{}]", name.empty() ? "quantity" : name, p.dimension.si_unit());
    }
    case ParamType::Choice:
      return fmt::format("{{{}}}", fmt::join(p.choices, "|"));
    case ParamType::Tree:
      return structure_text(p);
    default:
      return std::string(param_type_name(p.type));
  }
}

namespace {

// One parameter or field, its fields below it one level deeper.
void print_param(const ParamSpec& p, int depth) {
  const std::string indent(2 + 4 * depth, ' ');
  const std::string rng = p.has_range() ? " range " + p.range_text() : "";
  const int width = 22 - 4 * depth > 8 ? 22 - 4 * depth : 8;
  fmt::print("{}{:<{}} {:<26} default {}{}\n", indent, p.name, width, param_type_text(p),
             param_default_text(p), rng);
  if (!p.doc.empty()) fmt::print("{}    {}\n", indent, p.doc);
  if (p.unique) fmt::print("{}    unique: no two items may share it\n", indent);
  if (!p.binding.empty())
    fmt::print("{}    bound: the workflow's particles: section may give it as {}{}\n", indent,
               p.binding,
               p.binding_factor != 1.0 ? fmt::format(" (times {:g})", p.binding_factor) : "");
  for (const auto& b : p.item_bindings)
    fmt::print(
        "{}    bound: an item whose {} names a particle of the workflow's particles: section "
        "takes {} from <particle>.{}\n",
        indent, p.item_key, b.field, b.path);
  // A list's or map's item that is not a record: its range and doc on a line of their own (a
  // record item's fields follow below).
  if (p.type == ParamType::Tree && !p.item.empty() && p.item.front().shape != Shape::Record) {
    const ParamSpec& item = p.item.front();
    std::string text = item.has_range() ? "range " + item.range_text() : "";
    if (!item.doc.empty()) text += (text.empty() ? "" : ": ") + item.doc;
    if (!text.empty())
      fmt::print("{}    each {}: {}\n", indent, p.shape == Shape::Map ? "value" : "item", text);
  }
  const std::vector<ParamSpec>& fields =
      p.shape == Shape::Record ? p.fields : (p.item.empty() ? p.fields : p.item.front().fields);
  for (const ParamSpec& f : fields) print_param(f, depth + 1);
}

void print_port(const PortSpec& p) {
  if (p.kind == PortKind::Scalar) {
    fmt::print("  {:<22} scalar [{}]  {}\n", p.name, p.dimension.si_unit(), p.doc);
    return;
  }
  fmt::print("  {:<22} table{}{}  {}\n", p.name,
             p.schema.name.empty() ? "" : " <" + p.schema.name + ">",
             p.is_optional ? " (optional)" : "", p.doc);
  for (const auto& c : p.schema.columns)
    fmt::print("      {:<20} {:<8} [{}]  {}\n", c.name, column_type_name(c.type), c.unit, c.doc);
}

// The parameters under their headings, in the order of each heading's first parameter.
void print_params(const std::vector<ParamSpec>& params) {
  std::vector<std::string> groups;
  for (const ParamSpec& p : params)
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  for (const std::string& g : groups) {
    if (groups.size() > 1) fmt::print("\n {}:\n", g.empty() ? "other" : g);
    for (const ParamSpec& p : params)
      if (p.group == g) print_param(p, 0);
  }
}

int list_components(const Registry& registry) {
  if (registry.components().empty()) {
    std::vector<std::string> searched;
    for (const auto& p : registry.search_path()) searched.push_back(p.string());
    fmt::print(stderr, "no plugins found; searched: {}\n", fmt::join(searched, ":"));
    return 1;
  }
  for (const auto& [name, ref] : registry.components())
    fmt::print("{:<28} {:<8} {}\n", name, ref.component->version, ref.component->doc);
  return 0;
}

}  // namespace

int cmd_plugins(const std::vector<std::filesystem::path>& plugin_path, const std::string& show) {
  Registry registry(Registry::compose_search_path(plugin_path, {}));
  registry.load_all();
  for (const auto& p : registry.problems()) fmt::print(stderr, "warning: {}\n", p);
  if (show.empty()) return list_components(registry);
  auto it = registry.components().find(show);
  if (it == registry.components().end()) {
    fmt::print(stderr, "error: unknown plugin '{}'{}{}\n", show,
               did_you_mean(show, registry.component_names()), registry.search_hint());
    return 2;
  }
  const Component& c = *it->second.component;
  fmt::print("{} {}\n  {}\n  library: {} ({}, version {})\n", c.name, c.version, c.doc,
             it->second.library->library->name, it->second.library->path.string(),
             it->second.library->library->version);
  if (c.mpi_parallel)
    fmt::print(
        "  MPI-parallel: under `mpirun -np N maic run` each instance runs on the node's "
        "`ranks:` worker ranks (default: all N - 1)\n");
  fmt::print("\nparameters:\n");
  print_params(c.params);
  if (c.params.empty()) fmt::print("  (none)\n");
  fmt::print("\ninputs:\n");
  for (const auto& p : c.inputs) print_port(p);
  if (c.inputs.empty()) fmt::print("  (none)\n");
  fmt::print("\noutputs:\n");
  for (const auto& p : c.outputs) print_port(p);
  return 0;
}

}  // namespace maic::cli
