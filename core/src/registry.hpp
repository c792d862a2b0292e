// Finding and loading plugin libraries. A plugin is a shared object <library>.so exporting
// maic_plugin_entry (see maic/plugin.hpp), or a Python module <library>.py declaring
// COMPONENTS (python/bridge); it provides components named <library>.<name>.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "maic/plugin.hpp"

namespace maic {

struct LoadedLibrary {
  std::filesystem::path path;
  std::string hash;  // of the file, for provenance
  const Library* library = nullptr;
};

struct ComponentRef {
  const Component* component = nullptr;
  const LoadedLibrary* library = nullptr;
};

class Registry {
 public:
  // Directories in search order; earlier ones shadow later ones for the same library name.
  explicit Registry(std::vector<std::filesystem::path> search_path);
  ~Registry();

  // The search order: --plugin-path dirs, then MAIC_PLUGIN_PATH (colon-separated), then the
  // workflow's plugin_path (already made absolute), then the build and install defaults.
  static std::vector<std::filesystem::path> compose_search_path(
      const std::vector<std::filesystem::path>& cli,
      const std::vector<std::filesystem::path>& workflow);

  // Loads every plugin file found (for `maic plugins`).
  void load_all();
  // Finds a component, loading its library (by file name first, then by scanning). Null if none.
  const ComponentRef* find(const std::string& component_name);
  // Names of every component loaded so far.
  std::vector<std::string> component_names() const;
  const std::map<std::string, ComponentRef>& components() const { return components_; }
  // Files that were rejected, each with the reason (ABI mismatch, no entry point, dlopen error).
  const std::vector<std::string>& problems() const { return problems_; }
  // Throws maic::Error with the reason if this exact file cannot be used as a plugin.
  const LoadedLibrary& load_file(const std::filesystem::path& file);
  const std::vector<std::filesystem::path>& search_path() const { return dirs_; }
  // For an unknown plugin: the folders searched and how to add one.
  std::string search_hint() const;

 private:
  bool try_load(const std::filesystem::path& file);
  static const Library* load_native(const std::filesystem::path& file);  // a <library>.so
  std::vector<std::filesystem::path> candidates() const;

  std::vector<std::filesystem::path> dirs_;
  std::vector<std::unique_ptr<LoadedLibrary>> libraries_;
  std::map<std::string, ComponentRef> components_;
  std::map<std::string, std::filesystem::path> library_files_;  // library name -> file
  std::map<std::filesystem::path, std::string> failed_;         // file -> reason
  std::vector<std::string> problems_;
  bool scanned_ = false;
};

// Checks a component's own declaration (names, defaults within their ranges, unique ports);
// throws maic::Error describing the first defect. Run on every component the loader accepts.
void check_component(const Component& c, const std::string& library_name);

}  // namespace maic
