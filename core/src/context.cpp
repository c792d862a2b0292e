#include "context.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace maic {

InstanceContext::InstanceContext(const Component& component, const Params& params,
                                 std::map<std::string, const Datum*, std::less<>> inputs,
                                 std::uint64_t seed, int threads,
                                 std::filesystem::path workflow_dir,
                                 std::filesystem::path output_dir, std::string instance_name,
                                 ProgressSink* sink, const std::atomic<bool>* cancel)
    : component_(component),
      params_(params),
      inputs_(std::move(inputs)),
      seed_(seed),
      threads_(threads),
      workflow_dir_(std::move(workflow_dir)),
      output_dir_(std::move(output_dir)),
      name_(std::move(instance_name)),
      sink_(sink),
      cancel_(cancel) {}

bool InstanceContext::has_input(std::string_view port) const {
  return inputs_.count(port) > 0;
}

const Datum& InstanceContext::input(std::string_view port) const {
  auto it = inputs_.find(port);
  if (it == inputs_.end())
    throw Error(fmt::format("{}: input '{}' is not wired", component_.name, port));
  return *it->second;
}

const Table& InstanceContext::table(std::string_view port) const {
  if (auto* t = std::get_if<Table>(&input(port))) return *t;
  throw Error(fmt::format("{}: input '{}' carries a scalar, not a table", component_.name, port));
}

const Scalar& InstanceContext::scalar(std::string_view port) const {
  if (auto* s = std::get_if<Scalar>(&input(port))) return *s;
  throw Error(fmt::format("{}: input '{}' carries a table, not a scalar", component_.name, port));
}

const PortSpec* InstanceContext::output_spec(std::string_view port) const {
  for (const auto& p : component_.outputs)
    if (p.name == port) return &p;
  return nullptr;
}

void InstanceContext::set_output(std::string_view port, Table t) {
  if (!output_spec(port))
    throw Error(fmt::format("{} has no output port '{}'", component_.name, port));
  outputs_.insert_or_assign(std::string(port), Datum(std::move(t)));
}

void InstanceContext::set_output(std::string_view port, Scalar s) {
  if (!output_spec(port))
    throw Error(fmt::format("{} has no output port '{}'", component_.name, port));
  outputs_.insert_or_assign(std::string(port), Datum(std::move(s)));
}

void InstanceContext::progress(double fraction, std::string_view message) {
  if (sink_) sink_->report(name_, std::clamp(fraction, 0.0, 1.0), message);
}

void InstanceContext::warn(std::string_view message) {
  std::lock_guard lock(warn_mu_);  // a plugin may warn from its worker threads
  warnings_.emplace_back(message);
  if (sink_) sink_->warn(name_, message);
}

static std::string si_problem(const std::string& unit, Dimension want, bool check_dim) {
  try {
    Quantity q = parse_unit(unit);
    if (std::abs(q.value - 1.0) > 1e-12)
      return fmt::format("unit '{}' is not SI (1 {} = {:g} {})", unit, unit, q.value,
                         q.dimension.si_unit());
    if (check_dim && q.dimension != want)
      return fmt::format("unit '{}' is {}, expected {}", unit, q.dimension.describe(),
                         want.describe());
  } catch (const UnitError& e) {
    return e.what();
  }
  return {};
}

std::vector<std::string> port_violations(const PortSpec& port, const Datum& d) {
  std::vector<std::string> out;
  if (port.kind == PortKind::Scalar) {
    const Scalar* s = std::get_if<Scalar>(&d);
    if (!s) return {"a table was given where a scalar is declared"};
    if (auto p = si_problem(s->unit, port.dimension, true); !p.empty()) out.push_back(p);
    return out;
  }
  const Table* t = std::get_if<Table>(&d);
  if (!t) return {"a scalar was given where a table is declared"};
  out = schema_violations(*t, port.schema);
  for (const auto& c : t->columns())
    if (auto p = si_problem(c.unit(), {}, false); !p.empty())
      out.push_back(fmt::format("column '{}': {}", c.name(), p));
  return out;
}

std::map<std::string, Datum> InstanceContext::run() {
  // Producers that declare "any table" are checked here, where the consumer's needs are known.
  for (const auto& p : component_.inputs) {
    auto it = inputs_.find(p.name);
    if (it == inputs_.end()) continue;
    auto why = port_violations(p, *it->second);
    if (!why.empty())
      throw Error(fmt::format(
          "{}: input '{}' does not match its declaration{}: {}", component_.name, p.name,
          p.schema.name.empty() ? "" : " (schema '" + p.schema.name + "')", fmt::join(why, "; ")));
  }
  component_.run(*this);
  for (const auto& p : component_.outputs) {
    auto it = outputs_.find(p.name);
    if (it == outputs_.end())
      throw Error(fmt::format("{} did not set its output '{}'", component_.name, p.name));
    auto why = port_violations(p, it->second);
    if (!why.empty())
      throw Error(fmt::format(
          "{}: output '{}' does not match its declaration{}: {}", component_.name, p.name,
          p.schema.name.empty() ? "" : " (schema '" + p.schema.name + "')", fmt::join(why, "; ")));
  }
  return std::move(outputs_);
}

InstanceOutcome run_instance(InstanceContext& ctx) {
  InstanceOutcome o;
  try {
    o.outputs = ctx.run();
  } catch (const Cancelled&) {
    o.cancelled = true;
    o.error = "interrupted";
  } catch (const std::exception& e) {
    o.error = e.what();
  } catch (...) {
    o.error = "unknown exception";
  }
  o.warnings = ctx.warnings();
  return o;
}

}  // namespace maic
