#include "plugin/params.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/builder.hpp"
#include "maic/errors.hpp"
#include "maic/format.hpp"

namespace maic::md_plugin {

namespace {

const Choices<md::Kernel>& kernels() {
  static const Choices<md::Kernel> c{{"auto", md::Kernel::Auto},
                                     {"atom", md::Kernel::Atom},
                                     {"cluster", md::Kernel::Cluster},
                                     {"avx2", md::Kernel::Avx2},
                                     {"avx512", md::Kernel::Avx512}};
  return c;
}

void check_kernel(const Params& p) {
  const md::Kernel k = p.choice("kernel", kernels());
  if (k == md::Kernel::Avx2 && !md::cpu_has_avx2())
    throw InputError(p.value("kernel").where(),
                     "kernel: avx2 needs an x86-64 CPU with AVX2 and FMA, which this machine "
                     "lacks; allowed here: auto, atom, cluster");
  if (k == md::Kernel::Avx512 && !md::cpu_has_avx512())
    throw InputError(p.value("kernel").where(),
                     std::string("kernel: avx512 needs an x86-64 CPU with AVX-512F, AVX2 and "
                                 "FMA, which this machine lacks; allowed here: auto, atom, "
                                 "cluster") +
                         (md::cpu_has_avx2() ? ", avx2" : ""));
}

}  // namespace

std::vector<ParamSpec> common_params() {
  return {
      Param::real("epsilon", dim::energy, "LJ binding energy (thesis Table 2.1, argon)")
          .positive()
          .def("1.725e-21 J"),
      Param::real("sigma", dim::length, "LJ length (Table 2.1 corrected, docs/errata.md I4)")
          .positive()
          .def("3.44e-10 m"),
      Param::real("mass", dim::mass, "Mass of one molecule").positive().def("6.624e-26 kg"),
      Param::integer("molecules", "Molecules of particle 1 (FCC sphere)").range(13, 1e6).def(336),
      Param::integer("molecules_2", "Molecules of particle 2; 0: the same as molecules")
          .range(0, 1e6)
          .def(0),
      Param::real("angle", dim::none,
                  "Lattice rotation of particle 1 about z [rad]; particle 2 gets -angle (a mirror "
                  "pair; 0: parallel planes)")
          .range(-6.3, 6.3)
          .def(0.0),
      Param::real("offset", dim::none,
                  "Impact parameter b as a fraction of D = (D1 + D2)/2, D = 2 R_max + sigma")
          .range(0, 3)
          .def(0.0),
      Param::real("gap_sigma", dim::none,
                  "Initial gap along x, in sigma: between the D/2 spheres (the closest atoms are "
                  "then at least gap + 1 sigma apart head-on), or in md.collision with "
                  "gap_between: atoms the distance of the closest atoms")
          .above(0)
          .at_most(20)
          .def(2.0),
      Param::real("target_ke", dim::none,
                  "Equilibration kinetic energy per molecule, in epsilon (thesis: 0.0125)")
          .positive()
          .at_most(1)
          .def(0.0125),
      Param::real("cutoff_sigma", dim::none, "LJ cutoff in sigma (truncated and shifted)")
          .range(1.5, 6)
          .def(2.5),
      Param::real("dt_tau", dim::none,
                  "Time step in tau = sigma sqrt(m/epsilon); too large a step stops the run with "
                  "the energy-drift error")
          .positive()
          .at_most(0.1)
          .def(0.005),
      Param::real("drift_limit", dim::none,
                  "Largest |dE/E0| per 1000 steps before the run stops (NVE check)")
          .positive()
          .def(1e-3),
      Param::integer("steps",
                     "Contact window: steps after the free-flight time to first contact (at the "
                     "impact velocity) before the outcome is first evaluated")
          .range(100, 1e9)
          .def(20000),
      Param::integer("max_approach_steps",
                     "Cap on the free-flight approach added before the contact window (a run "
                     "that never touches is reported no_contact)")
          .range(0, 1e10)
          .def(2000000),
      Param::integer("window_steps", "Steps at the end of the run the outcome is judged on")
          .range(1, 1e9)
          .def(5000),
      Param::integer("extension_steps", "Steps added when the outcome is unclear")
          .range(1, 1e9)
          .def(10000),
      Param::integer("max_extensions", "Most extensions before 'undecided'").range(0, 100).def(4),
      Param::integer("sample_every", "Steps between samples of the observables")
          .range(1, 1e6)
          .def(100),
      Param::integer("equilibration_steps",
                     "Steps of rescaled NVE in the equilibration (then 1000 free NVE steps)")
          .range(0, 1e8)
          .def(2000),
      // Optional without a default: absent, the parameter is not part of the node's canonical
      // parameters, so the cache keys of workflows that do not set it are unchanged.
      Param::real("epsilon_12", dim::none,
                  "Cross-particle well depth as a fraction of epsilon: pairs of molecules in "
                  "different particles interact with epsilon_12 epsilon (head-on bouncing needs "
                  "epsilon_12 < 1; Nietiadi & Urbassek, Sci. Rep. 12 (2022) 10486); absent: 1, "
                  "one material")
          .range(0.01, 1)
          .optional(),
      Param::choice(
          "kernel", kernels(),
          "Pair-force kernel (docs/performance.md, \"MD force kernels\"): avx512 (cluster-pair "
          "lists, AVX-512), avx2 (the same lists, AVX2 + FMA), cluster (the same lists, "
          "portable scalar code), atom (the atom Verlet list), auto (avx512, else avx2, "
          "where the CPU has it, else atom). The "
          "physics is the same; the bits differ between kernels (summation order), "
          "and the kernel run is in each table's meta")
          .def("auto"),
  };
}

namespace {

double epsilon_12(const Params& p) {
  return p.has("epsilon_12") ? p.real("epsilon_12") : 1.0;
}

}  // namespace

void check_common(const Params& p) {
  check_kernel(p);
  const std::int64_t n2 = p.integer("molecules_2");
  if (n2 != 0 && n2 < 13)
    throw InputError(p.value("molecules_2").where(),
                     "molecules_2: " + std::to_string(n2) +
                         " molecules are too few for a sphere; allowed: 0 (same as molecules) or "
                         "[13, 1e6]");
  if (p.integer("window_steps") > p.integer("steps"))
    throw InputError(p.value("window_steps").where(),
                     "window_steps: " + std::to_string(p.integer("window_steps")) +
                         " is longer than steps (" + std::to_string(p.integer("steps")) +
                         "); allowed range [1, steps]");
  if (p.integer("sample_every") * 2 > p.integer("window_steps"))
    throw InputError(p.value("sample_every").where(),
                     "sample_every: " + std::to_string(p.integer("sample_every")) +
                         " leaves fewer than 2 samples in window_steps (" +
                         std::to_string(p.integer("window_steps")) +
                         "); allowed range [1, window_steps/2]");
}

md::Units units(const Params& p) {
  md::Units u;
  u.epsilon = p.real("epsilon");
  u.sigma = p.real("sigma");
  u.mass = p.real("mass");
  return u;
}

md::MDParams md_params(const Params& p, int threads) {
  md::MDParams m;
  m.cutoff = p.real("cutoff_sigma");
  m.dt = p.real("dt_tau");
  m.threads = std::max(1, threads);
  m.epsilon_12 = epsilon_12(p);
  m.kernel = p.choice("kernel", kernels());
  return m;
}

md::EquilibrationParams eq_params(const Params& p) {
  md::EquilibrationParams e;
  e.ke_per_molecule = p.real("target_ke");
  e.rescale_steps = p.integer("equilibration_steps");
  return e;
}

md::CollisionParams collision_params(const Params& p, const md::Units& u) {
  md::CollisionParams c;
  c.steps = p.integer("steps");
  c.observe_interval = static_cast<int>(p.integer("sample_every"));
  c.window_steps = p.integer("window_steps");
  c.max_approach_steps = p.integer("max_approach_steps");
  c.extension_steps = p.integer("extension_steps");
  c.max_extensions = static_cast<int>(p.integer("max_extensions"));
  c.drift_limit = p.real("drift_limit");
  c.units = u;
  return c;
}

int molecules_2(const Params& p) {
  const auto n2 = p.integer("molecules_2");
  return static_cast<int>(n2 == 0 ? p.integer("molecules") : n2);
}

// Sites never within the cutoff: the closest approach of two sites on straight lines is at
// least b - R1 - R2 (R = R_max of the lattice sites).
void check_reach(const Params& p) {
  const md::LJ lj(p.real("cutoff_sigma"), true);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  const md::ParticleShape s1 = md::build_fcc_sphere(static_cast<int>(p.integer("molecules")), a);
  const md::ParticleShape s2 = md::build_fcc_sphere(molecules_2(p), a);
  const double d = 0.5 * (s1.diameter + s2.diameter);
  const double b = p.real("offset") * d;
  if (b - s1.r_max - s2.r_max > lj.rc)
    throw InputError(p.value("offset").where(),
                     "offset: " + format_short(p.real("offset")) + " D (b = " + format_short(b) +
                         " sigma) keeps every pair of molecules beyond the cutoff (" +
                         format_short(lj.rc) +
                         " sigma): the particles cannot interact; allowed up to " +
                         format_short((s1.r_max + s2.r_max + lj.rc) / d) + " D");
}

void set_meta(Table& t, const Params& p, const md::Units& u, const md::MDParams& m) {
  t.meta["units"] = "SI; engine in reduced LJ units: sigma = " + format_short(u.sigma) +
                    " m, epsilon = " + format_short(u.epsilon) + " J, m = " + format_short(u.mass) +
                    " kg, tau = sigma sqrt(m/epsilon) = " + format_short(u.time()) +
                    " s, velocity unit sqrt(epsilon/m) = " + format_short(u.velocity()) + " m/s";
  t.meta["cutoff"] =
      format_short(m.cutoff) + " sigma = " + format_short(m.cutoff * u.sigma) + " m (shifted)";
  t.meta["dt"] = format_short(m.dt) + " tau = " + format_short(m.dt * u.time()) + " s";
  t.meta["target_ke"] = format_short(p.real("target_ke")) + " epsilon per molecule";
  t.meta["diameter_definition"] = "D = 2 R_max + sigma, R_max of the FCC lattice sites";
  t.meta["kernel"] = md::kernel_name(md::resolve_kernel(m));
  if (p.has("epsilon_12"))
    t.meta["epsilon_12"] = format_short(m.epsilon_12) +
                           " epsilon between molecules of different particles (epsilon within "
                           "each particle)";
}

// Engine std::invalid_argument / runtime_error carry their own explanation; name the node's
// parameters where the engine speaks of its own.
[[noreturn]] void rethrow_engine(const std::exception& e) {
  std::string m = e.what();
  if (m.find("overlapping placement") != std::string::npos) m += " (parameter gap_sigma)";
  if (m.find("energy drift") != std::string::npos) m += " (parameter dt_tau)";
  throw Error(m);
}

}  // namespace maic::md_plugin
