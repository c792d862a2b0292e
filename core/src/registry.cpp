#include "registry.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>

#include "hash.hpp"
#include "resolve.hpp"
#include "structure.hpp"

namespace fs = std::filesystem;

namespace maic {

Registry::Registry(std::vector<fs::path> search_path) : dirs_(std::move(search_path)) {}

// Libraries stay loaded for the life of the process: components hold code and statics.
Registry::~Registry() = default;

static std::vector<fs::path> split_path_list(const char* s) {
  std::vector<fs::path> out;
  if (!s) return out;
  std::string all(s);
  std::size_t start = 0;
  while (start <= all.size()) {
    std::size_t end = all.find(':', start);
    if (end == std::string::npos) end = all.size();
    if (end > start) out.emplace_back(all.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// The directory libmaic_core was loaded from (symlinks resolved), found at run time so that an
// installed tree works wherever it was installed (`cmake --install --prefix P`) or moved to.
static fs::path core_library_dir() {
  static const int anchor = 0;  // any object inside libmaic_core
  Dl_info info{};
  if (dladdr(&anchor, &info) == 0 || !info.dli_fname || !*info.dli_fname) return {};
  std::error_code ec;
  fs::path lib = fs::canonical(info.dli_fname, ec);
  if (ec) lib = fs::absolute(info.dli_fname, ec).lexically_normal();
  return lib.parent_path();
}

std::vector<fs::path> Registry::compose_search_path(const std::vector<fs::path>& cli,
                                                    const std::vector<fs::path>& workflow) {
  std::vector<fs::path> out = cli;
  for (auto& p : split_path_list(std::getenv("MAIC_PLUGIN_PATH"))) out.push_back(p);
  out.insert(out.end(), workflow.begin(), workflow.end());
  // The build tree's plugins only for the build tree's core: an installed maic does not pick up
  // modules from the tree it was built in.
  const fs::path libdir = core_library_dir();
  std::error_code ec;
  if (libdir.empty() || fs::equivalent(libdir, MAIC_BUILD_LIB_DIR, ec))
    out.emplace_back(MAIC_BUILD_PLUGIN_DIR);
  // Installed plugins sit beside the installed core: <libdir>/maic/plugins.
  if (!libdir.empty()) out.push_back(libdir / MAIC_INSTALL_PLUGIN_SUBDIR);
  return out;
}

std::vector<fs::path> Registry::candidates() const {
  std::vector<fs::path> out;
  for (const auto& dir : dirs_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if ((e.path().extension() == ".so" || e.path().extension() == ".py") && e.is_regular_file())
        here.push_back(e.path());
    std::sort(here.begin(), here.end());  // a stable order whatever the file system does
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

void check_component(const Component& c, const std::string& lib) {
  if (c.name.rfind(lib + ".", 0) != 0 || c.name.size() <= lib.size() + 1)
    throw Error(fmt::format("component '{}' must be named '{}.<name>'", c.name, lib));
  if (c.version.empty()) throw Error(fmt::format("component '{}' has no version", c.name));
  if (!c.run) throw Error(fmt::format("component '{}' has no run function", c.name));
  std::set<std::string> seen;
  for (const auto& p : c.params) {
    if (!seen.insert(p.name).second)
      throw Error(fmt::format("component '{}' declares parameter '{}' twice", c.name, p.name));
    // A binding names a particle and at least one field: "host.radius".
    auto bad_path = [](const std::string& path) {
      return path.empty() || path.front() == '.' || path.back() == '.' ||
             path.find("..") != std::string::npos;
    };
    if (!p.binding.empty() && (bad_path(p.binding) || p.binding.find('.') == std::string::npos))
      throw Error(
          fmt::format("component '{}': parameter '{}' binds to '{}'; expected "
                      "'<particle>.<field>[.<field>...]'",
                      c.name, p.name, p.binding));
    if (!p.item_bindings.empty() && (p.type != ParamType::Tree || p.item_key.empty()))
      throw Error(
          fmt::format("component '{}': parameter '{}' binds its items, which only a "
                      "structure parameter with an item key can",
                      c.name, p.name));
    for (const auto& b : p.item_bindings)
      if (b.field.empty() || bad_path(b.path))
        throw Error(fmt::format("component '{}': parameter '{}' binds item field '{}' to '{}'",
                                c.name, p.name, b.field, b.path));
    try {
      check_declaration(p, p.name, c.params);
    } catch (const Error& e) {
      throw Error(fmt::format("component '{}': {}", c.name, e.what()));
    }
    if (p.default_value) {
      try {
        resolve_param(p, *p.default_value);
        if (p.type == ParamType::Tree) check_structure(p, *p.default_value, Params{});
      } catch (const InputError& e) {
        throw Error(fmt::format("component '{}': default of '{}' is invalid: {}", c.name, p.name,
                                e.message));
      }
    }
  }
  for (const auto* ports : {&c.inputs, &c.outputs}) {
    std::set<std::string> names;
    for (const auto& p : *ports) {
      // A leading '.' is kept for the core's own entries in cache files.
      if (p.name.empty() || p.name[0] == '.' || p.name.find_first_of("/\n") != std::string::npos)
        throw Error(
            fmt::format("component '{}': port name '{}' must be non-empty, not start with "
                        "'.' and contain no '/' or newline",
                        c.name, p.name));
      if (!names.insert(p.name).second)
        throw Error(fmt::format("component '{}' declares port '{}' twice", c.name, p.name));
    }
  }
}

namespace {

// Checks that `file` is a whole 64-bit ELF shared object before dlopen maps it: a truncated one
// (a copy cut short, a full disk) killed maic with SIGBUS inside dlopen, which no error
// handling can catch (issue 16). Every program header's bytes and the section header table
// must lie inside the file. Throws Error naming what is wrong.
void check_elf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  Elf64_Ehdr eh{};
  if (!in.read(reinterpret_cast<char*>(&eh), sizeof eh) || ec ||
      std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64)
    throw Error(fmt::format("{} is not a 64-bit ELF shared library", file.string()));
  auto inside = [&](std::uint64_t off, std::uint64_t len) {
    return off <= size && len <= size - off;
  };
  if (eh.e_phentsize != sizeof(Elf64_Phdr) ||
      !inside(eh.e_phoff, std::uint64_t{eh.e_phnum} * eh.e_phentsize) ||
      !inside(eh.e_shoff, std::uint64_t{eh.e_shnum} * eh.e_shentsize))
    throw Error(
        fmt::format("{} is truncated or damaged: its ELF headers point past its end ({} "
                    "bytes)",
                    file.string(), size));
  for (unsigned i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    in.seekg(static_cast<std::streamoff>(eh.e_phoff + std::uint64_t{i} * sizeof ph));
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph) || !inside(ph.p_offset, ph.p_filesz))
      throw Error(
          fmt::format("{} is truncated or damaged: segment {} lies past its end ({} "
                      "bytes)",
                      file.string(), i, size));
  }
}

}  // namespace

// A module <library>.py: the Python bridge (python/bridge, built with the Python module) is
// loaded beside the core the first time one is found; without it, the file is a problem with
// its reason, as a plugin built for another core is. RTLD_GLOBAL: Python's own extension
// modules (numpy) look up the interpreter's symbols the bridge brought.
const Library* load_python_module(const fs::path& file) {
  using Entry = const Library* (*)(const char*, std::string*);
  static Entry entry = nullptr;
  static std::string why_not;
  if (!entry && why_not.empty()) {
    const fs::path bridge = core_library_dir() / "maic_python_bridge.so";
#ifdef MAIC_PYTHON_LIBRARY
    // Outside a Python process the interpreter's library comes first (the bridge needs its
    // symbols); inside one (`import maic`) the process already has them.
    if (!dlsym(RTLD_DEFAULT, "Py_IsInitialized") &&
        !dlopen(MAIC_PYTHON_LIBRARY, RTLD_NOW | RTLD_GLOBAL))
      why_not = fmt::format("components in Python need {}, which did not load: {}",
                            MAIC_PYTHON_LIBRARY, dlerror());
#endif
    void* h = why_not.empty() ? dlopen(bridge.c_str(), RTLD_NOW | RTLD_GLOBAL) : nullptr;
    if (why_not.empty() && !h)
      why_not = fmt::format("components in Python need {}, which did not load: {}", bridge.string(),
                            dlerror());
    else if (h && !(entry = reinterpret_cast<Entry>(dlsym(h, "maic_python_library"))))
      why_not = bridge.string() + " does not export maic_python_library";
  }
  if (!entry) throw Error(fmt::format("cannot load {}: {}", file.string(), why_not));
  std::string error;
  const Library* lib = entry(fs::absolute(file).c_str(), &error);
  if (!lib) throw Error(error);
  return lib;
}

const LoadedLibrary& Registry::load_file(const fs::path& file) {
  for (const auto& l : libraries_)
    if (l->path == file) return *l;
  const Library* lib = file.extension() == ".py" ? load_python_module(file) : load_native(file);
  if (!lib || lib->name.empty())
    throw Error(fmt::format("{}: plugin library has no name", file.string()));
  for (const auto& c : lib->components) {
    try {
      check_component(c, lib->name);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: {}", file.string(), e.what()));
    }
  }
  auto loaded = std::make_unique<LoadedLibrary>();
  loaded->path = fs::absolute(file);
  loaded->hash = hash_file(file);
  loaded->library = lib;
  libraries_.push_back(std::move(loaded));
  return *libraries_.back();
}

const Library* Registry::load_native(const fs::path& file) {
  check_elf(file);
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw Error(fmt::format("cannot load plugin {}: {}", file.string(), dlerror()));
  auto entry =
      reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
  if (!entry) {
    dlclose(handle);
    throw Error(fmt::format("{} is not a maic plugin: it does not export {}", file.string(),
                            MAIC_PLUGIN_ENTRY_NAME));
  }
  const maic_plugin_header* header = entry();
  if (!header || header->abi_version != MAIC_ABI_VERSION) {
    unsigned got = header ? header->abi_version : 0;
    // Read core_version only when the ABI matches far enough to trust the pointer's meaning:
    // the header layout is fixed across ABI versions, so this is safe.
    std::string built = header && header->core_version ? header->core_version : "?";
    dlclose(handle);
    throw Error(fmt::format(
        "{} was built against maic core ABI {} (core {}), but this core has ABI {} (core {}); "
        "rebuild the plugin",
        file.string(), got, built, MAIC_ABI_VERSION, MAIC_VERSION_STRING));
  }
  try {
    return header->library();
  } catch (const std::exception& e) {
    throw Error(
        fmt::format("{}: the plugin failed while describing itself: {}", file.string(), e.what()));
  }
}

bool Registry::try_load(const fs::path& file) {
  if (failed_.count(file)) return false;
  for (const auto& l : libraries_)
    if (l->path == fs::absolute(file)) return true;
  try {
    // A library name already provided by an earlier directory shadows this file.
    const LoadedLibrary& l = load_file(file);
    if (library_files_.count(l.library->name)) return true;
    library_files_[l.library->name] = l.path;
    for (const auto& c : l.library->components) components_[c.name] = ComponentRef{&c, &l};
    return true;
  } catch (const Error& e) {
    failed_[file] = e.what();
    problems_.push_back(e.what());
    return false;
  }
}

void Registry::load_all() {
  if (scanned_) return;
  for (const auto& f : candidates()) try_load(f);
  scanned_ = true;
}

const ComponentRef* Registry::find(const std::string& name) {
  if (auto it = components_.find(name); it != components_.end()) return &it->second;
  auto dot = name.find('.');
  if (dot != std::string::npos && !scanned_) {
    // Fast path: the file named after the library, in search order.
    const std::string lib = name.substr(0, dot);
    if (!library_files_.count(lib)) {
      bool found = false;
      for (const auto& dir : dirs_) {
        for (const char* ext : {".so", ".py"}) {
          fs::path f = dir / (lib + ext);
          std::error_code ec;
          if (fs::is_regular_file(f, ec)) {
            try_load(f);
            found = true;
            break;
          }
        }
        if (found) break;
      }
    }
    if (auto it = components_.find(name); it != components_.end()) return &it->second;
  }
  load_all();
  if (auto it = components_.find(name); it != components_.end()) return &it->second;
  return nullptr;
}

std::string Registry::search_hint() const {
  std::string dirs;
  for (const auto& d : dirs_) dirs += (dirs.empty() ? "" : ", ") + d.string();
  return "; searched: " + (dirs.empty() ? std::string("no folder") : dirs) +
         " (a plugin elsewhere: `--plugin-path DIR`, MAIC_PLUGIN_PATH or the workflow's "
         "`plugin_path:`)";
}

std::vector<std::string> Registry::component_names() const {
  std::vector<std::string> out;
  for (const auto& [n, _] : components_) out.push_back(n);
  return out;
}

}  // namespace maic
