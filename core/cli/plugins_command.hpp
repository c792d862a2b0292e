// `maic plugins [NAME]`: the components the plugin folders offer, or one component's parameters
// (grouped under their headings, structures field by field), inputs and outputs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "maic/params.hpp"

namespace maic::cli {

// How `maic plugins show` writes a parameter (also given by the Python module's plugins()):
// its SI unit ("1" for a number), its type ("length [m]", "{a|b}", "list of records", ...)
// and its default ("(required)" when it has none).
std::string param_unit(const ParamSpec& p);
std::string param_type_text(const ParamSpec& p);
std::string param_default_text(const ParamSpec& p);

int cmd_plugins(const std::vector<std::filesystem::path>& plugin_path, const std::string& show);

}  // namespace maic::cli
