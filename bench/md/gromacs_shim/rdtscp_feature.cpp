// Preloaded into Debian's `gmx mdrun` (GROMACS 2022.5) by bench/md/compare_gromacs.sh, only on a
// machine whose /proc/cpuinfo does not list rdtscp. Some VMs hide the RDTSCP bit in CPUID while
// the instruction itself executes; Debian builds GROMACS with RDTSCP timing on, and mdrun then
// refuses to start ("compiled to use the rdtscp CPU instruction ... not supported"). This wraps
// gmx::CpuInfo::detect() and adds that one feature to the detected set; nothing else changes.
// (The other way is a GROMACS build with -DGMX_USE_RDTSCP=OFF.)
//
// The layout below mirrors gmx::CpuInfo of src/gromacs/hardware/cpuinfo.h in 2022.5: two enums,
// the brand string, family/model/stepping, the std::set<Feature> of features, then members this
// code does not touch. Feature::X86_Rdtscp is 35 and SupportLevel::Features 2 in that header.
#include <dlfcn.h>

#include <set>
#include <string>

namespace {

struct CpuInfoPrefix {
  int support_level;
  int vendor;
  std::string brand;
  int family, model, stepping;
  std::set<int> features;
};

constexpr int kSupportLevelFeatures = 2;
constexpr int kFeatureX86Rdtscp = 35;

using Detect = void* (*)(void*);

}  // namespace

// gmx::CpuInfo gmx::CpuInfo::detect(): a static member returning the object through the hidden
// result pointer (Itanium C++ ABI), so it is called and wrapped as void* f(void* result).
extern "C" void* _ZN3gmx7CpuInfo6detectEv(void* result) {
  static const Detect next = reinterpret_cast<Detect>(dlsym(RTLD_NEXT, "_ZN3gmx7CpuInfo6detectEv"));
  next(result);
  auto* info = static_cast<CpuInfoPrefix*>(result);
  if (info->support_level >= kSupportLevelFeatures) info->features.insert(kFeatureX86Rdtscp);
  return result;
}
