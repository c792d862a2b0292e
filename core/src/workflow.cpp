#include "workflow.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "maic/suggest.hpp"
#include "maic/units.hpp"

namespace fs = std::filesystem;

namespace maic {

static Location at(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return Location{file, 0, 0};
  return Location{file, m.line + 1, m.column + 1};
}

static Value plain_scalar(const std::string& s, Location where) {
  if (s == "~" || s == "null" || s == "Null" || s == "NULL" || s.empty())
    return Value::null_at(where);
  if (s == "true" || s == "True" || s == "TRUE") return Value(true, where);
  if (s == "false" || s == "False" || s == "FALSE") return Value(false, where);
  // A number starts with a digit, a sign or a point: "inf" and "nan" stay text (as in units.cpp).
  const std::size_t lead = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (s.size() <= lead || !(std::isdigit(static_cast<unsigned char>(s[lead])) || s[lead] == '.'))
    return Value(s, where);
  std::int64_t i = 0;
  const char* ibegin = s.data() + (s[0] == '+' ? 1 : 0);
  auto [pi, ei] = std::from_chars(ibegin, s.data() + s.size(), i);
  if (ei == std::errc() && pi == s.data() + s.size()) return Value(i, where);
  double d = 0;
  if (parse_decimal(s, d)) return Value(d, where);  // the one number syntax (maic/units.hpp)
  return Value(s, where);  // "1e400" stays text: a parameter then reports it out of range
}

// Limits on what a parsed document may expand to. An alias is a reference, so a few bytes can
// name a tree of any size ("billion laughs": 7 levels of 10 aliases are 10^7 nodes) or none at
// all (`&d [*d]` contains itself). A document without aliases has fewer nodes than bytes, so
// the budget is a multiple of the file's size; nesting has a fixed limit far above any workflow.
struct ConvertBudget {
  std::string file;
  std::size_t nodes_left = 0;
  std::size_t budget = 0;
};
constexpr int kMaxDepth = 64;

static Value convert(const YAML::Node& n, ConvertBudget& b, int depth) {
  const std::string& file = b.file;
  Location where = at(file, n.Mark());
  if (depth > kMaxDepth)
    throw InputError(where, fmt::format("nesting deeper than {} levels (an alias that contains "
                                        "itself, or a runaway structure)",
                                        kMaxDepth));
  if (b.nodes_left == 0)
    throw InputError(where, fmt::format("the document expands to more than {} values (aliases "
                                        "that multiply each other); write the data out or "
                                        "read it from a file",
                                        b.budget));
  --b.nodes_left;
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return Value::null_at(where);
    case YAML::NodeType::Scalar:
      // yaml-cpp tags quoted scalars "!" and plain ones "?": quotes mean "this is text".
      if (n.Tag() == "!") return Value(n.Scalar(), where);
      return plain_scalar(n.Scalar(), where);
    case YAML::NodeType::Sequence: {
      Value::List l;
      for (const auto& item : n) l.push_back(convert(item, b, depth + 1));
      return Value(std::move(l), where);
    }
    case YAML::NodeType::Map: {
      Value::Map m;
      std::unordered_set<std::string> seen;
      for (const auto& kv : n) {
        if (!kv.first.IsScalar())
          throw InputError(at(file, kv.first.Mark()), "a mapping key must be a plain value");
        std::string key = kv.first.as<std::string>();
        if (!seen.insert(key).second)
          throw InputError(at(file, kv.first.Mark()), fmt::format("duplicate key '{}'", key));
        Value item = convert(kv.second, b, depth + 1);
        // "key:" with no value has no position of its own; point at the key.
        if (item.is_null()) item = Value::null_at(at(file, kv.first.Mark()));
        item.set_key_where(at(file, kv.first.Mark()));
        m.emplace_back(key, std::move(item));
      }
      return Value(std::move(m), where);
    }
  }
  return Value();
}

Value parse_yaml(const std::string& text, const std::string& file_label) {
  try {
    ConvertBudget b{file_label, 0, 0};
    b.budget = b.nodes_left = std::max<std::size_t>(100000, 4 * text.size());
    return convert(YAML::Load(text), b, 0);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's parser stops nesting at its own depth with no reason but "bad file".
    throw InputError(at(file_label, e.mark),
                     fmt::format("YAML syntax: {}{}", e.msg,
                                 e.msg == "bad file" ? " (e.g. nesting deeper than the parser's "
                                                       "limit of about 500 levels)"
                                                     : ""));
  }
}

// A name that becomes an HDF5 group or a file name: no separators, no spaces and no control
// characters (a newline or a NUL validated before and then failed when results.h5 was written).
static bool bad_name(const std::string& name) {
  return name.empty() || name.find_first_of("./[] ") != std::string::npos ||
         std::any_of(name.begin(), name.end(),
                     [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

// The name as a message can show it: control characters escaped.
static std::string shown(const std::string& name) {
  std::string out;
  for (char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else
      out += c;
  return out;
}

static void check_keys(const Value& map, const std::vector<std::string>& allowed,
                       std::string_view what, Diagnostics& diag) {
  for (const auto& [k, v] : map.as_map()) {
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      diag.error(v.key_where(), fmt::format("unknown {} key '{}'{}; allowed: {}", what, k,
                                            did_you_mean(k, allowed), fmt::join(allowed, ", ")));
  }
}

static void parse_inputs(const Value& v, NodeDecl& node, Diagnostics& diag) {
  if (!v.is_map()) {
    diag.error(v.where(), "'inputs' must map input ports to 'node.port'");
    return;
  }
  for (const auto& [port, src] : v.as_map()) {
    if (!src.is_string()) {
      diag.error(src.where(),
                 fmt::format("input '{}' must be 'node.port', got {}", port, src.brief()));
      continue;
    }
    const std::string& s = src.as_string();
    auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) {
      diag.error(src.where(), fmt::format("input '{}' must be 'node.port', got '{}'", port, s));
      continue;
    }
    node.inputs.push_back(InputDecl{port, s.substr(0, dot), s.substr(dot + 1), src.where()});
  }
}

// The largest `ranks:` a node may ask for (a bound for the messages' sizes, not a limit anyone
// meets: mpirun's own rank count is checked when the run starts).
constexpr std::int64_t kMaxRanks = 1 << 20;

static NodeDecl parse_node(const std::string& name, const Value& v, Diagnostics& diag) {
  NodeDecl node;
  node.name = name;
  node.where = v.key_where();
  if (!v.is_map()) {
    diag.error(v.where(), fmt::format("node '{}' must be a mapping with a 'plugin' key", name));
    return node;
  }
  check_keys(v, {"plugin", "params", "sweep", "sample", "foreach", "ranks", "inputs", "doc"},
             "node", diag);
  if (const Value* p = v.find("plugin"); p && p->is_string() && !p->as_string().empty()) {
    node.plugin = p->as_string();
    node.plugin_where = p->where();
    // The library is a plain name looked up on the plugin path, never a path: `/x/abs.comp`
    // would load /x/abs.so (issue 16, security).
    const std::string lib = node.plugin.substr(0, node.plugin.find('.'));
    if (lib.empty() || !std::all_of(lib.begin(), lib.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
        }))
      diag.error(p->where(), fmt::format("plugin: '{}': the library '{}' must be a plain name "
                                         "(letters, digits, '_', '-'), found on the plugin path; "
                                         "a path is not allowed",
                                         node.plugin, lib));
  } else {
    diag.error(p ? p->where() : v.where(),
               fmt::format("node '{}' needs 'plugin: <library>.<component>'", name));
  }
  if (const Value* p = v.find("params")) {
    if (p->is_map())
      node.params = p->as_map();
    else
      diag.error(p->where(), "'params' must be a mapping of parameter names to values");
  }
  if (const Value* s = v.find("sweep")) {
    if (!s->is_map()) {
      diag.error(s->where(), "'sweep' must map parameter names to lists of values");
    } else {
      for (const auto& [k, list] : s->as_map()) {
        if (!list.is_list() || list.as_list().empty())
          diag.error(list.key_where(),
                     fmt::format("sweep '{}' must be a non-empty list of values", k));
        else
          node.sweep.emplace_back(k, list);
      }
    }
  }
  if (const Value* s = v.find("sample")) {
    if (!node.sweep.empty())
      diag.error(s->key_where(),
                 "a node takes either 'sweep' or 'sample', not both (run the "
                 "sweep's points as separate nodes)");
    node.sample = *s;
  }
  if (const Value* f = v.find("foreach")) {
    if (f->is_string() && !f->as_string().empty()) {
      node.foreach = f->as_string();
      node.foreach_where = f->where();
    } else {
      diag.error(f->where(),
                 fmt::format("'foreach' must name an upstream node, got {}", f->brief()));
    }
  }
  if (const Value* r = v.find("ranks")) {
    node.ranks_where = r->where();
    if (r->kind() == Value::Kind::Int && r->as_int() >= 1 && r->as_int() <= kMaxRanks)
      node.ranks = static_cast<int>(r->as_int());
    else
      diag.error(r->where(), fmt::format("'ranks' must be a whole number of MPI ranks in [1, {}], "
                                         "got {}",
                                         kMaxRanks, r->brief()));
  }
  if (const Value* i = v.find("inputs")) parse_inputs(*i, node, diag);
  return node;
}

// `particles:` and `materials:` are mappings from names to mappings of fields; what the fields
// mean is the components' business (they bind to them), so only the shape is checked here.
static void parse_definitions(const Value& section, std::string_view what, Diagnostics& diag) {
  if (!section.is_map() || section.as_map().empty()) {
    diag.error(section.where(),
               fmt::format("'{}' must map names to their definitions, e.g. {}", what,
                           what == "particles" ? "'host: {material: pmma, radius: 100 um}'"
                                               : "'my_glass: {like: glass, poisson_ratio: 0.22}'"));
    return;
  }
  for (const auto& [name, v] : section.as_map()) {
    if (bad_name(name))
      diag.error(v.key_where(),
                 fmt::format("{} name '{}' may not contain '.', '/', '[', ']', "
                             "spaces or control characters",
                             what == "particles" ? "particle" : "material", shown(name)));
    if (!v.is_map())
      diag.error(v.where(),
                 fmt::format("{}.{}: expected a mapping of fields, got {}", what, name, v.brief()));
  }
}

// A workflow larger than this is not one someone wrote (sweeps and designs make instances from
// a few lines; data belongs in files that nodes read).
constexpr std::uintmax_t kMaxWorkflowBytes = 16u << 20;

Workflow load_workflow(const fs::path& file, Diagnostics& diag) {
  // A FIFO or a device would block the read forever or never end: only regular files.
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(Location{file.string()},
                     fs::exists(file, ec) ? "not a regular file: a workflow must be a file (not "
                                            "a FIFO, device or directory)"
                                          : "no such file");
  if (fs::file_size(file, ec) > kMaxWorkflowBytes)
    throw InputError(Location{file.string()},
                     fmt::format("the file is {} bytes, more than the {} a workflow may have",
                                 fs::file_size(file, ec), kMaxWorkflowBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(Location{file.string()}, "cannot read the workflow file");
  std::stringstream ss;
  ss << in.rdbuf();
  Workflow wf;
  wf.file = fs::absolute(file).lexically_normal();
  wf.text = ss.str();
  const std::string label = file.string();
  Value root = parse_yaml(wf.text, label);
  if (!root.is_map())
    throw InputError(root.is_null() ? Location{label, 1, 1} : root.where(),
                     "a workflow is a mapping that starts with 'maic: 1'");

  check_keys(
      root,
      {"maic", "name", "seed", "plugin_path", "particles", "materials", "sample", "nodes", "doc"},
      "top-level", diag);
  const Value* version = root.find("maic");
  if (!version) {
    diag.error(Location{label, 1, 1}, "missing format version: add 'maic: 1' at the top");
  } else if (version->is_string()) {
    diag.error(version->where(),
               fmt::format("the format version is a number: write 'maic: {}' without quotes",
                           kWorkflowFormat));
  } else if (version->kind() != Value::Kind::Int || version->as_int() != kWorkflowFormat) {
    diag.error(version->where(),
               fmt::format("unsupported workflow format 'maic: {}'; this maic reads version {}",
                           version->brief(), kWorkflowFormat));
  }
  if (const Value* n = root.find("name")) {
    if (n->is_string())
      wf.name = n->as_string();
    else
      diag.error(n->where(), "'name' must be a string");
  }
  if (wf.name.empty()) wf.name = file.stem().string();
  if (const Value* s = root.find("seed")) {
    if (s->kind() == Value::Kind::Int && s->as_int() >= 0)
      wf.seed = static_cast<std::uint64_t>(s->as_int());
    else
      diag.error(s->where(),
                 fmt::format("'seed' must be a non-negative integer, got '{}'", s->brief()));
  }
  if (const Value* pp = root.find("plugin_path")) {
    wf.plugin_path_where = pp->key_where();
    Value::List dirs = pp->is_list() ? pp->as_list() : Value::List{*pp};
    for (const auto& d : dirs) {
      if (!d.is_string()) {
        diag.error(d.where(), "'plugin_path' entries must be directory names");
        continue;
      }
      fs::path p(d.as_string());
      wf.plugin_path.push_back(p.is_absolute() ? p : (wf.dir() / p).lexically_normal());
    }
  }
  for (const char* section : {"particles", "materials"})
    if (const Value* d = root.find(section)) parse_definitions(*d, section, diag);
  if (const Value* p = root.find("particles"); p && p->is_map()) wf.particles = *p;
  if (const Value* m = root.find("materials"); m && m->is_map()) wf.materials = *m;
  if (const Value* d = root.find("sample")) wf.sample = *d;  // checked with the plan (design.hpp)
  const Value* nodes = root.find("nodes");
  if (!nodes || !nodes->is_map() || nodes->as_map().empty()) {
    diag.error(nodes ? nodes->where() : Location{label, 1, 1},
               "'nodes' must be a mapping of node names to node definitions");
    return wf;
  }
  for (const auto& [name, v] : nodes->as_map()) {
    if (bad_name(name))
      diag.error(v.where(), fmt::format("node name '{}' may not contain '.', '/', '[', ']', "
                                        "spaces or control characters",
                                        shown(name)));
    wf.nodes.push_back(parse_node(name, v, diag));
  }
  return wf;
}

}  // namespace maic
