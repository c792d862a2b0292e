// The md module as it ships: opened with dlopen like `maic` does, its components run through
// maic::invoke (parameter resolution, validate hooks and port checks included), and the chapter-2
// workflow through the maic command. Small particles, short runs.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include "maic/validity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "maic/invoke.hpp"

namespace {

namespace fs = std::filesystem;
using maic::Table;
using maic::Value;

const maic::Library& md_library() {
  static const maic::Library* lib = [] {
    void* handle = dlopen(MAIC_MD_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(dlerror());
    auto entry =
        reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
    if (!entry) throw std::runtime_error("no " MAIC_PLUGIN_ENTRY_NAME " in " MAIC_MD_PLUGIN);
    const maic_plugin_header* header = entry();
    if (header->abi_version != MAIC_ABI_VERSION) throw std::runtime_error("ABI mismatch");
    return header->library();
  }();
  return *lib;
}

const maic::Component& component(std::string_view name) {
  for (const auto& c : md_library().components)
    if (c.name == name) return c;
  throw std::runtime_error("no component " + std::string(name));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const maic::InputError& e) {
    return e.message;
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Tiny but physical: 55 molecules, a short run.
Value::Map tiny(Value::Map extra = {}) {
  Value::Map p{{"molecules", 55},     {"steps", 2000},          {"window_steps", 1000},
               {"sample_every", 50},  {"gap_sigma", 1.0},       {"equilibration_steps", 300},
               {"max_extensions", 1}, {"extension_steps", 1000}};
  for (auto& [k, v] : extra) {
    auto it = std::find_if(p.begin(), p.end(), [&](const auto& e) { return e.first == k; });
    if (it != p.end())
      it->second = v;
    else
      p.emplace_back(k, v);
  }
  return p;
}

std::map<std::string, maic::Datum> run(std::string_view c, const Value::Map& p,
                                       const maic::InvokeOptions& o = {}) {
  return maic::invoke(component(c), p, {}, o);
}

TEST(MdModule, DeclaresItsComponents) {
  EXPECT_EQ(md_library().name, "md");
  ASSERT_EQ(md_library().components.size(), 2u);
  EXPECT_EQ(md_library().components[0].name, "md.collision");
  EXPECT_EQ(md_library().components[1].name, "md.critical_velocity");
}

TEST(MdPlugin, BadInputNamesTheParameterAndRange) {
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"molecules", 5}}));
            }).find("molecules"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"molecules", 5}}));
            }).find("[13, 1e+06]"),
            std::string::npos)
      << error_of([] {
           run("md.collision", tiny({{"molecules", 5}}));
         });
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"molecules_2", 7}}));
            }).find("molecules_2: 7 molecules are too few"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"window_steps", 5000}}));
            }).find("window_steps: 5000 is longer than steps"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"gap_sigma", 0.0}}));
            }).find("gap_sigma"),
            std::string::npos);
  // Sites of two 55-molecule particles (R_max ~ 2.5 sigma) at b = 2 D ~ 11 sigma never come
  // within the 2.5 sigma cutoff: refused before running.
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"offset", 2.0}}));
            }).find("cannot interact"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              run("md.critical_velocity", tiny({{"v_low", "100 m/s"}, {"v_high", "50 m/s"}}));
            }).find("v_high: 50 m/s must exceed v_low"),
            std::string::npos);
}

TEST(MdPlugin, GapBetweenAtomsPlacesTheClosestAtomsAtTheRequestedDistance) {
  // Thesis sec. 2.2: "4 Angstrom apart" = the closest molecules, 4e-10/3.44e-10 = 1.163 sigma.
  maic::InvokeOptions o;
  o.threads = 1;
  const double want = 4e-10 / 3.44e-10;
  auto out = run("md.collision",
                 tiny({{"gap_between", "atoms"},
                       {"gap_sigma", want},
                       {"velocity", "0 m/s"},
                       {"steps", 200},
                       {"window_steps", 100},
                       {"max_extensions", 0},
                       {"equilibration_steps", 100}}),
                 o);
  const Table& r = std::get<Table>(out.at("outcome"));
  EXPECT_EQ(r.meta.at("gap_between"), "atoms");
  EXPECT_NEAR(std::stod(r.meta.at("closest_distance")), want, 1e-6);
  // the faceted surfaces lie inside the D/2 spheres: the solved sphere gap is below want - 1
  EXPECT_LT(std::stod(r.meta.at("sphere_gap")), want - 1.0);
  // adhesion: the continuum estimates next to the measurement, in SI, obeying their laws
  const Table& a = std::get<Table>(out.at("adhesion"));
  const double w = a.f64("work_of_adhesion")[0], R = a.f64("radius_eff")[0];
  const double K = a.f64("contact_modulus")[0], A = a.f64("hamaker_constant")[0];
  EXPECT_EQ(a.column("work_of_adhesion").unit(), "J/m^2");
  EXPECT_EQ(a.column("youngs_modulus").unit(), "Pa");
  EXPECT_NEAR(R, r.f64("diameter")[0] / 4.0, 1e-15);  // R1 R2/(R1 + R2), R = D/2, equal sizes
  EXPECT_NEAR(a.f64("jkr_neck_diameter")[0], 2.0 * std::cbrt(6.0 * M_PI * w * R * R / K),
              1e-9 * R);  // JKR 1971, zero load
  const double d0 = want * 3.44e-10;
  EXPECT_NEAR(a.f64("closest_distance")[0], d0, 1e-15);
  EXPECT_NEAR(a.f64("hamaker_force_start")[0], A * 2.0 * R / (12.0 * d0 * d0),
              1e-9 * a.f64("hamaker_force_start")[0]);  // A R/(12 D^2), R = D_particle/2 = 2 R_eff
  EXPECT_GT(a.f64("mean_attraction")[0], 0.0);          // at rest 4 Angstrom apart: they attract
  EXPECT_GE(a.i64("approach_samples")[0], 1);
  EXPECT_GT(a.f64("neck_diameter")[0], 0.0);  // 1.16 sigma < 1.5 sigma: in contact from the start
  // the default measures between the spheres: closest atoms about gap + 1 sigma apart or more
  auto sph = run("md.collision",
                 tiny({{"gap_sigma", want},
                       {"steps", 200},
                       {"window_steps", 100},
                       {"max_extensions", 0},
                       {"equilibration_steps", 100}}),
                 o);
  const Table& rs = std::get<Table>(sph.at("outcome"));
  EXPECT_EQ(rs.meta.at("gap_between"), "spheres");
  EXPECT_GT(std::stod(rs.meta.at("closest_distance")), want + 0.9);
  // a closest-atom gap below the 0.8 sigma overlap limit is refused by the validate hook
  const std::string e = error_of([] {
    run("md.collision", tiny({{"gap_between", "atoms"}, {"gap_sigma", 0.5}}));
  });
  EXPECT_NE(e.find("gap_sigma: 0.5 sigma between the closest atoms"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.8, 20]"), std::string::npos) << e;
  EXPECT_NE(error_of([] {
              run("md.collision", tiny({{"gap_between", "touching"}}));
            }).find("gap_between"),
            std::string::npos);
}

TEST(MdPlugin, TooLargeATimeStepFailsWithTheDriftMonitorMessage) {
  const std::string e = error_of([] {
    run("md.collision", tiny({{"dt_tau", 0.06}, {"velocity", "300 m/s"}}));
  });
  EXPECT_NE(e.find("energy drift"), std::string::npos) << e;
  EXPECT_NE(e.find("dt = 0.03 tau"), std::string::npos) << e;
  EXPECT_NE(e.find("dt_tau"), std::string::npos) << e;
}

// The kernel `auto` picks on this CPU (the md engine's resolve_kernel; the plugin tests do not
// link the engine, and an x86-64 build has every kernel).
std::string auto_kernel() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2 && __builtin_cpu_supports("avx512f")) return "avx512";
  if (avx2) return "avx2";
#endif
  return "atom";
}

TEST(MdPlugin, SlowHeadOnSticksWithSiTables) {
  const fs::path dir = fs::temp_directory_path() / ("maic_md_plugin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  maic::InvokeOptions o;
  o.output_dir = dir;
  o.threads = 1;
  auto out = run("md.collision",
                 tiny({{"velocity", "20 m/s"},
                       {"trajectory_every", 500},
                       {"steps", 6000},
                       {"window_steps", 3000},
                       {"max_extensions", 2},
                       {"extension_steps", 3000}}),
                 o);
  const Table& h = std::get<Table>(out.at("history"));
  const Table& r = std::get<Table>(out.at("outcome"));
  EXPECT_EQ(r.str("outcome").at(0), "stick") << r.str("reason").at(0);
  // samples every 50 steps of 0.005 tau, tau = sigma sqrt(m/epsilon) of the default argon
  const double tau = 3.44e-10 * std::sqrt(6.624e-26 / 1.725e-21);
  ASSERT_GE(h.rows(), 121u);
  EXPECT_NEAR(h.f64("time")[1] - h.f64("time")[0], 50 * 0.005 * tau, 1e-9 * tau);
  EXPECT_EQ(h.column("separation").unit(), "m");
  EXPECT_EQ(h.column("relative_velocity").unit(), "m/s");
  EXPECT_EQ(h.column("temperature_1").unit(), "K");
  EXPECT_EQ(h.column("total_energy").unit(), "J");
  // initial relative speed is the requested 20 m/s (COM velocities of equilibrated particles are 0)
  EXPECT_NEAR(h.f64("relative_velocity")[0], 20.0, 1e-6);
  // NVE: total energy conserved to the drift limit
  const auto& e = h.f64("total_energy");
  EXPECT_NEAR(e.back(), e.front(), 2e-3 * std::abs(e.front()));
  // a sticking pair ends closer than the sum of the radii and with a neck
  EXPECT_LT(h.f64("separation").back(), r.f64("diameter")[0]);
  EXPECT_GT(h.f64("neck_diameter").back(), 3.44e-10);
  EXPECT_GT(r.f64("contact_time")[0], 0.0);
  EXPECT_NE(r.meta.at("cutoff").find("2.5 sigma"), std::string::npos);
  EXPECT_NE(r.meta.at("units").find("tau"), std::string::npos);
  // kernel auto: the widest SIMD cluster kernel the CPU has, else the atom list
  EXPECT_EQ(r.meta.at("kernel"), auto_kernel());
  // trajectory: frames at steps 0, 500, ..., each N + 2 lines
  std::ifstream xyz(dir / "md.collision.xyz");  // <instance name>.xyz
  ASSERT_TRUE(xyz) << (dir / "md.collision.xyz");
  int lines = 0;
  for (std::string l; std::getline(xyz, l);) ++lines;
  EXPECT_EQ(lines % 112, 0);
  EXPECT_GE(lines / 112, 13);
  fs::remove_all(dir);
}

// The kernels (parameter kernel) sum the same pairs in other orders: the same collision gives the
// same outcome and equal observables to round-off grown over the run (a short, cold contact).
TEST(MdPlugin, EveryKernelGivesTheSameCollision) {
  maic::InvokeOptions o;
  o.threads = 1;
  std::vector<std::string> names = {"atom", "cluster", "auto"};  // auto: avx512, avx2 or atom
  if (auto_kernel() != "atom") names.push_back("avx2");
  std::vector<Table> outcome;
  for (const auto& k : names) {
    auto out = run("md.collision", tiny({{"velocity", "20 m/s"}, {"kernel", k}}), o);
    outcome.push_back(std::get<Table>(out.at("outcome")));
    if (k != "auto") {
      EXPECT_EQ(outcome.back().meta.at("kernel"), k);
    }
  }
  for (std::size_t i = 1; i < outcome.size(); ++i) {
    EXPECT_EQ(outcome[i].str("outcome").at(0), outcome[0].str("outcome").at(0)) << names[i];
    EXPECT_NEAR(outcome[i].f64("contact_time")[0], outcome[0].f64("contact_time")[0],
                1e-3 * outcome[0].f64("contact_time")[0])
        << names[i];
  }
}

TEST(MdPlugin, CriticalVelocityTableFitsTheSharedSchema) {
  maic::InvokeOptions o;
  o.threads = 1;  // one thread: 2-thread teams of small systems crawl on a loaded machine
  // 152 molecules at 0.75 D: the engine test brackets v_crit near 400-450 m/s, so this bracket
  // is found with two runs and no bisection (tolerance 0.5).
  auto out = run("md.critical_velocity",
                 tiny({{"molecules", 152},
                       {"offset", 0.75},
                       {"seeds", 1},
                       {"tolerance", 0.5},
                       {"v_low", "355 m/s"},
                       {"v_high", "500 m/s"},
                       {"steps", 6000},
                       {"window_steps", 2000},
                       {"extension_steps", 3000},
                       {"max_extensions", 2},
                       {"equilibration_steps", 500},
                       {"max_runs", 6}}),
                 o);
  const Table& t = std::get<Table>(out.at("critical_velocity"));
  ASSERT_EQ(t.rows(), 1u);
  EXPECT_EQ(t.i64("molecules")[0], 152);
  EXPECT_DOUBLE_EQ(t.f64("epsilon")[0], 1.725e-21);
  EXPECT_DOUBLE_EQ(t.f64("offset")[0], 0.75);
  const double vs = t.f64("v_stick")[0], vc = t.f64("v_crit")[0], vn = t.f64("v_nonstick")[0];
  EXPECT_LT(vs, vc);
  EXPECT_LT(vc, vn);
  EXPECT_GE(t.f64("v_spread")[0], 0.0);
  EXPECT_LE(t.f64("v_spread")[0], vn - vs);
  EXPECT_EQ(t.meta.at("schema"), "critical_velocity");
  const auto range = maic::valid_range(t, "impact_velocity");
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->lo, 0.0);
  EXPECT_GE(range->hi, vn * (1 - 1e-3));  // the fastest run is at least the non-sticking end
  EXPECT_TRUE(maic::valid_range(t, "diameter").has_value());
  const Table& runs = std::get<Table>(out.at("runs"));
  EXPECT_EQ(static_cast<std::int64_t>(runs.rows()), t.i64("runs")[0]);
}

TEST(MdPlugin, AnOpenBracketIsAnErrorOrAReportedNaNNeverANumber) {
  // Head-on full-strength particles stick (or, in these short runs, stay undecided) at 15-60 m/s;
  // max_runs 3 stops the search before any decided non-sticking run: the bracket is open.
  maic::InvokeOptions o;
  o.threads = 1;
  const Value::Map p =
      tiny({{"seeds", 1}, {"v_low", "30 m/s"}, {"v_high", "60 m/s"}, {"max_runs", 3}});
  const std::string e = error_of([&] { run("md.critical_velocity", p, o); });
  EXPECT_NE(e.find("no seed found both a sticking and a decided non-sticking"), std::string::npos)
      << e;
  EXPECT_NE(e.find("the bracket is open: stuck up to"), std::string::npos) << e;
  Value::Map q = p;
  q.emplace_back("open_brackets", Value("report"));
  const auto out = run("md.critical_velocity", q, o);
  const Table& t = std::get<Table>(out.at("critical_velocity"));
  ASSERT_EQ(t.rows(), 1u);
  EXPECT_TRUE(std::isnan(t.f64("v_crit")[0]));
  // v_stick: the fastest run that stuck; v_nonstick 0: no decided non-stick
  const Table& runs = std::get<Table>(out.at("runs"));
  double fastest = 0;
  for (std::size_t i = 0; i < runs.rows(); ++i) {
    EXPECT_TRUE(runs.str("outcome")[i] == "stick" || runs.str("outcome")[i] == "undecided");
    if (runs.str("outcome")[i] == "stick") fastest = std::max(fastest, runs.f64("velocity")[i]);
  }
  EXPECT_GT(fastest, 0.0);
  EXPECT_EQ(t.f64("v_stick")[0], fastest);
  EXPECT_EQ(t.f64("v_nonstick")[0], 0.0);
  EXPECT_EQ(std::get<Table>(out.at("seeds")).i64("bracketed")[0], 0);
}

// --- the workflow through the maic command ---------------------------------------------------

int sh(const std::string& cmd, std::string* out = nullptr) {
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  std::string s;
  while (std::fgets(buf.data(), buf.size(), p)) s += buf.data();
  if (out) *out = s;
  return WEXITSTATUS(::pclose(p));
}

TEST(MdWorkflow, Table23ValidatesAndATinyVersionRunsEndToEnd) {
  const fs::path wf = fs::path(MAIC_SOURCE_DIR) / "workflows" / "md_table_2_3.yaml";
  std::string log;
  ASSERT_EQ(sh(std::string(MAIC_EXE) + " validate " + wf.string(), &log), 0) << log;
  // Tiny copy: 55 molecules and 1000 steps instead of the shipped 152 and 20000.
  std::ifstream in(wf);
  std::stringstream text;
  text << in.rdbuf();
  std::string y = std::regex_replace(text.str(), std::regex("molecules: 152[^\n]*"),
                                     "molecules: 55\n      steps: 1000\n      window_steps: 500\n"
                                     "      max_extensions: 0\n      equilibration_steps: 200");
  y = std::regex_replace(y, std::regex("\n *steps: 20000[^\n]*"), "");
  const fs::path dir =
      fs::temp_directory_path() / ("maic_md_workflow_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.yaml") << y;
  ASSERT_EQ(sh(std::string(MAIC_EXE) + " run " + (dir / "tiny.yaml").string() + " -o " +
                   (dir / "out").string(),
               &log),
            0)
      << log;
  std::string dump;
  ASSERT_EQ(sh("h5dump -A " + (dir / "out" / "results.h5").string(), &dump), 0) << dump;
  for (const char* g : {"table_2_3", "head_on", "offset_075_fast", "offset_12_fast"}) {
    EXPECT_NE(dump.find("GROUP \"" + std::string(g) + "\""), std::string::npos) << g;
  }
  // the four epsilons of the sweep, one outcome row each, with the swept column in J
  std::string eps;
  ASSERT_EQ(
      sh("h5dump -d /nodes/table_2_3/outcome/epsilon " + (dir / "out" / "results.h5").string(),
         &eps),
      0)
      << eps;
  EXPECT_NE(eps.find("DATASPACE  SIMPLE { ( 4 ) / ( 4 ) }"), std::string::npos) << eps;
  EXPECT_NE(eps.find("1.725e-23"), std::string::npos) << eps;
  EXPECT_NE(eps.find("\"J\""), std::string::npos) << eps;
  std::string v;
  ASSERT_EQ(sh("h5dump -a /nodes/head_on/outcome/final_relative_velocity/unit " +
                   (dir / "out" / "results.h5").string(),
               &v),
            0)
      << v;
  EXPECT_NE(v.find("\"m/s\""), std::string::npos) << v;
  std::string s;
  ASSERT_EQ(sh("h5dump -a /nodes/head_on/history/separation/unit " +
                   (dir / "out" / "results.h5").string(),
               &s),
            0);
  EXPECT_NE(s.find("\"m\""), std::string::npos) << s;
  fs::remove_all(dir);
}

}  // namespace
