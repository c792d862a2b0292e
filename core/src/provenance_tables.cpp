#include "provenance_tables.hpp"

#include <cmath>
#include <limits>

#include "maic/format.hpp"

namespace maic::h5 {

namespace {

using Strings = std::vector<std::string>;
using Ints = std::vector<std::int64_t>;

ProvColumn text(std::string name, Strings v) {
  return {std::move(name), "", std::move(v)};
}
ProvColumn ints(std::string name, Ints v) {
  return {std::move(name), "1", std::move(v)};
}

// One parameter value in a row: its text, its value as a number (NaN when it is not one), its
// unit and type. A real parameter's number is SI (its unit given), written in full precision;
// structured values are their canonical text.
struct ValueColumns {
  Strings value, unit, type;
  std::vector<double> si;

  void add(const Value& v, const std::string* real_unit) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (v.kind() == Value::Kind::Bool) {
      push(v.as_bool() ? "true" : "false", v.as_bool() ? 1.0 : 0.0, "1", "bool");
    } else if (v.kind() == Value::Kind::Int && !real_unit) {
      push(std::to_string(v.as_int()), static_cast<double>(v.as_int()), "1", "int");
    } else if (v.is_number()) {
      push(format_exact(v.as_real()), v.as_real(), real_unit ? *real_unit : "1", "real");
    } else if (v.is_string()) {
      push(v.as_string(), nan, "", "string");
    } else {
      push(v.canonical(), nan, "", "canonical");
    }
  }
  void push(std::string text, double number, std::string u, std::string t) {
    value.push_back(std::move(text));
    si.push_back(number);
    unit.push_back(std::move(u));
    type.push_back(std::move(t));
  }
  void append_to(std::vector<ProvColumn>& cols) {
    cols.push_back(text("value", std::move(value)));
    cols.push_back({"value_si", "1", std::move(si)});  // in the row's unit
    cols.push_back(text("unit", std::move(unit)));
    cols.push_back(text("type", std::move(type)));
  }
};

const std::string* find_unit(const std::map<std::string, std::string>& units,
                             const std::string& name) {
  auto it = units.find(name);
  return it == units.end() ? nullptr : &it->second;
}

ProvTable nodes_table(const std::vector<NodeRecord>& nodes) {
  Strings node, component, version, lib_path, lib_version, lib_hash, status, error, foreach, joined;
  Ints instances, distinct, threads;
  std::vector<double> wall;
  for (const NodeRecord& n : nodes) {
    node.push_back(n.node);
    component.push_back(n.component);
    version.push_back(n.component_version);
    lib_path.push_back(n.library_path);
    lib_version.push_back(n.library_version);
    lib_hash.push_back(n.library_hash);
    status.push_back(n.status);
    error.push_back(n.error);
    foreach
      .push_back(n.foreach);
    std::string j;
    for (const auto& s : n.joined) j += (j.empty() ? "" : "; ") + s;
    joined.push_back(j);
    instances.push_back(n.instances);
    distinct.push_back(n.distinct_instances);
    threads.push_back(n.threads);
    wall.push_back(n.wall_seconds);
  }
  return {"nodes",
          {text("node", node), text("component", component), text("component_version", version),
           text("library_path", lib_path), text("library_version", lib_version),
           text("library_hash", lib_hash), text("status", status), text("error", error),
           text("foreach", foreach), text("joined", joined), ints("instances", instances),
           ints("distinct_instances", distinct), ints("threads", threads),
           ProvColumn{"wall_seconds", "s", wall}}};
}

ProvTable instances_table(const std::vector<NodeRecord>& nodes, bool mpi) {
  Strings node, key;
  Ints index, rank, ranks;
  std::vector<std::uint64_t> seed;
  for (const NodeRecord& n : nodes)
    for (const InstanceRecord& r : n.runs) {
      node.push_back(n.node);
      index.push_back(r.index);
      seed.push_back(r.seed);
      key.push_back(r.cache_key);
      rank.push_back(r.rank);
      ranks.push_back(n.ranks);
    }
  ProvTable t{"instances",
              {text("node", node), ints("instance", index), ProvColumn{"seed", "1", seed},
               text("cache_key", key)}};
  // the rank that ran it (the first of its group), and how many ranks ran it (an MPI-parallel
  // component's group; 1 for the others)
  if (mpi) t.columns.push_back(ints("mpi_rank", rank));
  if (mpi) t.columns.push_back(ints("mpi_ranks", ranks));
  return t;
}

ProvTable warnings_table(const std::vector<NodeRecord>& nodes) {
  Strings node, message;
  for (const NodeRecord& n : nodes)
    for (const std::string& w : n.warnings) {
      node.push_back(n.node);
      message.push_back(w);
    }
  return {"warnings", {text("node", node), text("message", message)}};
}

ProvTable params_table(const std::vector<NodeRecord>& nodes) {
  Strings node, name, origin;
  ValueColumns values;
  for (const NodeRecord& n : nodes)
    for (const auto& [k, v] : n.params) {
      node.push_back(n.node);
      name.push_back(k);
      values.add(v, find_unit(n.param_units, k));
      auto from = n.param_origins.find(k);
      origin.push_back(from == n.param_origins.end() ? "" : from->second);
    }
  ProvTable t{"params", {text("node", node), text("name", name)}};
  values.append_to(t.columns);
  t.columns.push_back(text("from", origin));
  return t;
}

ProvTable sweep_table(const std::vector<NodeRecord>& nodes) {
  Strings node, name;
  Ints instance;
  ValueColumns values;
  for (const NodeRecord& n : nodes)
    for (const auto& [k, list] : n.sweep) {
      const std::string* unit = find_unit(n.sweep_units, k);
      if (!unit) unit = find_unit(n.param_units, k);
      const Value::List one{list};
      const Value::List& points = list.is_list() ? list.as_list() : one;
      for (std::size_t i = 0; i < points.size(); ++i) {
        node.push_back(n.node);
        instance.push_back(static_cast<std::int64_t>(i));
        name.push_back(k);
        values.add(points[i], unit);
      }
    }
  ProvTable t{"sweep", {text("node", node), ints("instance", instance), text("name", name)}};
  values.append_to(t.columns);
  return t;
}

}  // namespace

std::vector<ProvTable> provenance_tables(const std::vector<NodeRecord>& nodes, bool mpi) {
  return {nodes_table(nodes), instances_table(nodes, mpi), warnings_table(nodes),
          params_table(nodes), sweep_table(nodes)};
}

}  // namespace maic::h5
