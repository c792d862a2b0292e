#include "maic/invoke.hpp"

#include <fmt/format.h>

#include "context.hpp"
#include "resolve.hpp"

namespace maic {

std::map<std::string, Datum> invoke(const Component& component, const Value::Map& params,
                                    const std::map<std::string, Datum>& inputs,
                                    const InvokeOptions& options) {
  Diagnostics diag;
  Params resolved = resolve_params(component, params, Location{"<invoke>"}, diag);
  if (!diag.ok()) throw diag.errors.front();
  std::map<std::string, const Datum*, std::less<>> wired;
  for (const auto& port : component.inputs) {
    auto it = inputs.find(port.name);
    if (it == inputs.end()) {
      if (!port.is_optional)
        throw Error(fmt::format("{}: input '{}' is required", component.name, port.name));
      continue;
    }
    auto why = port_violations(port, it->second);
    if (!why.empty())
      throw Error(
          fmt::format("{}: input '{}': {}", component.name, port.name, fmt::join(why, "; ")));
    wired[port.name] = &it->second;
  }
  for (const auto& entry : inputs) {
    const std::string& name = entry.first;
    if (std::none_of(component.inputs.begin(), component.inputs.end(),
                     [&](const auto& p) { return p.name == name; }))
      throw Error(fmt::format("{} has no input port '{}'", component.name, name));
  }
  InstanceContext ctx(component, resolved, std::move(wired), options.seed, options.threads,
                      options.workflow_dir, options.output_dir, component.name, nullptr, nullptr);
  return ctx.run();
}

}  // namespace maic
