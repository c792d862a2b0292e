#include "graph.hpp"

#include <fmt/format.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/topological_sort.hpp>

#include <algorithm>

#include "resolve.hpp"

namespace maic {

using DagGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

namespace {
// Records the DFS stack so that a back edge u -> v yields the cycle v ... u.
struct CycleFinder : boost::default_dfs_visitor {
  std::vector<std::size_t>* stack;
  std::vector<std::size_t>* cycle;
  void discover_vertex(std::size_t v, const DagGraph&) const { stack->push_back(v); }
  void finish_vertex(std::size_t, const DagGraph&) const { stack->pop_back(); }
  void back_edge(boost::graph_traits<DagGraph>::edge_descriptor e, const DagGraph& g) const {
    if (!cycle->empty()) return;
    std::size_t u = boost::source(e, g), v = boost::target(e, g);
    auto it = std::find(stack->begin(), stack->end(), v);
    cycle->assign(it, stack->end());
    if (cycle->empty() || cycle->back() != u) cycle->push_back(u);
  }
};
}  // namespace

std::vector<std::size_t> topological_order(std::size_t n, const std::vector<Edge>& edges,
                                           std::vector<std::size_t>& cycle) {
  DagGraph g(n);
  for (const auto& [a, b] : edges) boost::add_edge(a, b, g);
  cycle.clear();
  std::vector<std::size_t> stack;
  std::vector<boost::default_color_type> colors(n);
  boost::depth_first_search(g, boost::visitor(CycleFinder{{}, &stack, &cycle})
                                   .color_map(boost::make_iterator_property_map(
                                       colors.begin(), boost::get(boost::vertex_index, g))));
  if (!cycle.empty()) return {};
  std::vector<std::size_t> reversed;
  boost::topological_sort(g, std::back_inserter(reversed));
  return {reversed.rbegin(), reversed.rend()};
}

static std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string plan_to_dot(const Plan& plan) {
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box];\n",
                                dot_escape(plan.workflow.name));
  for (const auto& n : plan.nodes) {
    std::string label = n.name() + "\\n" + n.decl.plugin;
    if (n.swept()) label += fmt::format("\\nsweep x{}", n.instances.size());
    out += fmt::format("  \"{}\" [label=\"{}\"];\n", dot_escape(n.name()), label);
  }
  // Three kinds of edge: instance to instance (foreach or a shared design: dashed), a swept
  // source's instances joined into one table (bold red, with their count), and a plain one.
  for (const auto& n : plan.nodes)
    for (const auto& in : n.inputs) {
      const PlanNode& src = plan.nodes[in.source];
      std::string kind;
      if (in.stride > 0)
        kind = "\\n(per instance)\", style=dashed";
      else if (src.instances.size() > 1)
        kind = fmt::format(
            "\\n(joins {} instances)\", style=bold, color=firebrick, "
            "fontcolor=firebrick",
            src.instances.size());
      else
        kind = "\"";
      out += fmt::format("  \"{}\" -> \"{}\" [label=\"{} -> {}{}];\n", dot_escape(src.name()),
                         dot_escape(n.name()), in.source_port, in.port, kind);
    }
  return out + "}\n";
}

}  // namespace maic
