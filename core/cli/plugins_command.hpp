// `maic plugins [NAME]`: the components the plugin folders offer, or one component's parameters
// (grouped under their headings, structures field by field), inputs and outputs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace maic::cli {

int cmd_plugins(const std::vector<std::filesystem::path>& plugin_path, const std::string& show);

}  // namespace maic::cli
