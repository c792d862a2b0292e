// The impact library: Rogers-Reed impacts of a guest on a host (thesis ch. 3) and the contact and
// adhesion of a guest riding on colliding hosts (thesis sec. 4.4.1). This layer turns parameters
// into engine inputs and engine results into tables; every formula is in engine/, the material
// file in plugin/materials.cpp and the table building in plugin/impacts.cpp, plugin/guest_host.cpp.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/contact_mechanics.hpp"
#include "engine/rogers_reed.hpp"
#include "engine/vdw.hpp"
#include "maic/plugin.hpp"
#include "maic/record.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/meta.hpp"
#include "plugin/force_reconstruction.hpp"
#include "plugin/guest_host.hpp"
#include "plugin/impacts.hpp"
#include "plugin/load_sharing.hpp"
#include "plugin/materials.hpp"
#include "plugin/pair_params.hpp"
#include "plugin/sticking_law.hpp"
#include "plugin/text.hpp"

namespace {

using namespace maic;
using namespace maic::impact_plugin;
namespace fs = std::filesystem;
using Formulas = impact::RogersReedInput::Formulas;

// --- shared parameters and checks -------------------------------------------------------------

std::vector<ParamSpec> pair_params() {
  return {
      guest_material_param(),
      host_material_param(),
      guest_radius_param(),
      Param::real("yield_stress", dim::pressure,
                  "Uniaxial yield stress Y of the body that yields; Rogers-Reed's limiting "
                  "pressure is the peak Hertz pressure at first yield, 1.6 Y (corrected; Y in "
                  "thesis mode), Maugis-Pollock's hardness 3 Y. Default (0 or omitted): the "
                  "softer material's, i.e. the lower yield stress")
          .non_negative()
          .def(0.0),
      Param::choice("formulas", {"thesis", "corrected"},
                    "Rogers-Reed equations: corrected (docs/errata.md column c) or the recipe that "
                    "reproduces the thesis's printed numbers (docs/errata.md column b')")
          .def("corrected"),
      materials_file_param(),
  };
}

// The materials file's contents: part of the cache key, so that editing the file reruns the nodes
// that read it.
std::string materials_text(const Params& p, const fs::path& workflow_dir) {
  const auto file = materials_file(p, workflow_dir);
  if (!file) return {};
  std::ifstream in(*file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct Pair {
  Material guest, host;
  double yield_stress = 0;   // Y [Pa]
  double yield_poisson = 0;  // Poisson's ratio of the body that yields
  std::string yield_label;
};

// The materials and the yield stress; std::nullopt when the materials file cannot be located yet
// (a relative `materials` in a validate hook that does not know the workflow directory).
std::optional<Pair> resolve_pair(const Params& p, const std::optional<fs::path>& workflow_dir) {
  if (p.given("yield_stress") && !(p.real("yield_stress") > 0))
    throw InputError(p.value("yield_stress").where(),
                     "yield_stress: must be > 0, allowed range (0, inf) Pa; leave it out to use "
                     "the softer material's");
  const auto file = materials_file(p, workflow_dir);
  if (!file) return std::nullopt;
  if (!fs::exists(*file)) {
    if (p.given("materials"))
      throw InputError(p.value("materials").where(), "materials: no such file: " + file->string());
    throw Error("the materials file shipped with the plugin is missing: " + file->string());
  }
  const MaterialLibrary lib = MaterialLibrary::load(*file);
  Pair pair;
  pair.guest = resolve_material(p.value("guest"), "guest", lib);
  pair.host = resolve_material(p.value("host"), "host", lib);
  const Material& soft = pair.guest.yield_stress <= pair.host.yield_stress ? pair.guest : pair.host;
  pair.yield_poisson = soft.poisson_ratio;
  if (p.given("yield_stress")) {
    pair.yield_stress = p.real("yield_stress");
    pair.yield_label = "given";
  } else {
    pair.yield_stress = soft.yield_stress;
    pair.yield_label = "the softer material's (" + soft.name + ")";
  }
  return pair;
}

Formulas formulas(const Params& p) {
  return p.string("formulas") == "thesis" ? Formulas::thesis : Formulas::corrected;
}

// --- impact.rogers_reed ----------------------------------------------------------------------

impact::RogersReedInput rogers_reed_input(const Params& p, const Pair& pair) {
  impact::RogersReedInput in;
  in.guest_density = pair.guest.density;
  in.guest_E = pair.guest.youngs_modulus;
  in.guest_nu = pair.guest.poisson_ratio;
  in.host_E = pair.host.youngs_modulus;
  in.host_nu = pair.host.poisson_ratio;
  in.guest_radius = p.real("guest_radius");
  in.host_radius = p.real("host_radius");
  // Rogers-Reed's y is the peak Hertz pressure at first yield, 1.6 Y (Johnson 1985 sec. 6.2;
  // docs/errata.md I42); thesis mode takes Y itself, as sec. 3.2 does with 15 MPa.
  in.yield_stress = formulas(p) == Formulas::thesis
                        ? pair.yield_stress
                        : impact::hertz_first_yield_pressure(pair.yield_stress, pair.yield_poisson);
  in.velocity = p.real("velocity");
  if (p.given("load")) in.load = p.real("load");
  in.work_of_adhesion = impact::work_of_adhesion(
      pair.guest.surface_energy_dispersive, pair.guest.surface_energy_polar,
      pair.host.surface_energy_dispersive, pair.host.surface_energy_polar);
  in.formulas = formulas(p);
  return in;
}

void validate_rogers_reed(const Params& p) {
  const auto pair = resolve_pair(p, workflow_dir_of(p));
  if (!pair || !p.given("load")) return;
  const impact::RogersReedInput in = rogers_reed_input(p, *pair);
  const double pull_off = impact::jkr_pull_off(
      in.work_of_adhesion, impact::effective_radius(in.guest_radius, in.host_radius));
  if (*in.load < -pull_off)
    throw InputError(p.value("load").where(), "load: " + format_g(*in.load) +
                                                  " N is below the JKR pull-off; allowed range [" +
                                                  format_g(-pull_off) + ", inf) N (-1.5 pi w R_C)");
}

void run_rogers_reed(RunContext& ctx) {
  const Pair pair = *resolve_pair(ctx.params(), ctx.workflow_dir());
  const impact::RogersReedInput in = rogers_reed_input(ctx.params(), pair);
  const ImpactLabels labels{pair.guest.name, pair.host.name, pair.yield_label,
                            in.load ? "given" : "the guest's weight m g"};
  ImpactsTable out = impacts_table(in, ctx.real("coverage"), labels);
  out.table.meta["yield_pressure"] =
      format_g(in.yield_stress, 10) + " Pa: Rogers-Reed's y, " +
      (formulas(ctx.params()) == Formulas::thesis
           ? std::string("the yield stress itself (thesis mode)")
           : "the peak Hertz pressure at first yield, " +
                 format_g(in.yield_stress / pair.yield_stress, 4) +
                 " Y for the yielding body's Poisson ratio (Johnson 1985 sec. 6.2)");
  for (const auto& w : out.warnings) ctx.warn(w);
  ctx.set_output("impacts", std::move(out.table));
}

Component rogers_reed() {
  Component c;
  c.name = "impact.rogers_reed";
  c.version = "1";
  c.doc =
      "Rogers-Reed elastic-plastic impact of a guest sphere on a host (thesis ch. 3): psi, h_e, "
      "Q_e, Q_p, Q_pe, r_p, H_p and the JKR energies P1, U_M, U_S, U_T of the adhered guest";
  c.params = pair_params();
  c.params.push_back(Param::real("host_radius", dim::length, "Host radius (inf: a plane)")
                         .positive()
                         .def("100 um")
                         .binds("host.radius"));
  c.params.push_back(Param::real("velocity", dim::velocity, "Normal impact velocity")
                         .non_negative()
                         .def("1 mm/s"));
  c.params.push_back(Param::real("load", dim::force,
                                 "External load P0 on the adhered guest; when omitted, the "
                                 "guest's weight m g")
                         .optional());
  c.params.push_back(Param::real("coverage", dim::none,
                                 "Host surface fraction for the impact-count estimate (thesis: "
                                 "40 %)")
                         .positive()
                         .at_most(1)
                         .def(0.4));
  c.outputs = {Port::table("impacts", impacts_schema(),
                           "One row, SI; meta: formulas, not_reproducible, notes")};
  c.validate = validate_rogers_reed;
  c.run = run_rogers_reed;
  c.cache_extra = materials_text;  // the materials file joins the cache key
  return c;
}

// --- impact.guest_host -----------------------------------------------------------------------

// Declared (the core checks the shape and each item), kept here for maic::strings and reals.
const ParamSpec& pairs_spec() {
  static const ParamSpec s =
      Param::list("pairs",
                  Param::string("pair",
                                "A species pair '<a>-<b>' as the collisions table's "
                                "pair column names it, e.g. host-host"),
                  "Species pairs of the collisions to evaluate (a pair also matches with its "
                  "species swapped), e.g. [host-host, magnet-host]")
          .at_least_items(1)
          .def(Value(Value::List{Value("host-host")}));
  return s;
}

const ParamSpec& species_materials_spec() {
  static const ParamSpec s =
      Param::map("species_materials",
                 Param::tree("material", std::string("The species' material") + kMaterialDoc),
                 "Materials of the colliding species for force_from: hertz_impact, {species: "
                 "material}, e.g. {magnet: magnet}; the species 'host' has the host material "
                 "unless given")
          .def(Value(Value::Map{}));
  return s;
}

Value default_coverage_levels() {
  Value::List l;
  for (double x : {0.0, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7,
                   0.8, 0.9, 1.0})
    l.push_back(Value(x));
  return Value(std::move(l));
}

const ParamSpec& coverage_spec() {
  static const ParamSpec s =
      Param::list("coverage",
                  Param::real("level", dim::none,
                              "A coverage level: the projected fraction of the host surface "
                              "covered by guests")
                      .range(0, 1),
                  "Projected guest coverage levels of each host surface, in [0, 1] and strictly "
                  "ascending, at which the force is shared (load_sharing: shared); the coating "
                  "model interpolates between them")
          .at_least_items(1)
          .def(default_coverage_levels());
  return s;
}

// The species pairs: the core checked that they are a non-empty list of strings; an empty
// string names no pair.
std::vector<std::string> pair_names(const Value& v) {
  std::vector<std::string> out = strings(pairs_spec(), v);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k].empty())
      throw InputError(v.as_list()[k].where(),
                       "pairs[" + std::to_string(k) +
                           "]: expected a species pair such as host-host, got an empty string");
  return out;
}

// The coverage levels: the core checked a non-empty list of numbers in [0, 1]; here their number
// and their order.
std::vector<double> coverage_levels(const Value& v) {
  // Every collision is evaluated at every level: a bound keeps a long list from multiplying the
  // bonds table without end.
  constexpr std::size_t kMaxLevels = 1000;
  if (v.as_list().size() > kMaxLevels)
    throw InputError(v.where(), "coverage: " + std::to_string(v.as_list().size()) +
                                    " levels; allowed at most " + std::to_string(kMaxLevels));
  const std::vector<double> out = reals(coverage_spec(), v);
  for (std::size_t k = 1; k < out.size(); ++k)
    if (!(out[k] > out[k - 1]))
      throw InputError(v.as_list()[k].where(), "coverage[" + std::to_string(k) +
                                                   "]: the levels must be strictly ascending (" +
                                                   v.as_list()[k].brief() + " after " +
                                                   format_g(out[k - 1]) + ")");
  return out;
}

std::vector<std::string> num_list(const std::vector<double>& x) {
  std::vector<std::string> out;
  for (double v : x) out.push_back(format_g(v));
  return out;
}

// What the bonds will say before the run: the guest's size, for the sticking criterion's range
// check in the coating models (Component::advise).
std::map<std::string, Table> declare_guest_host(const Params& p) {
  Table t;
  t.meta[schemas::meta::kGuestRadius] = format_exact(p.real("guest_radius"));
  return {{"bonds", std::move(t)}};
}

void validate_guest_host(const Params& p) {
  pair_names(p.value("pairs"));
  coverage_levels(p.value("coverage"));
  resolve_pair(p, workflow_dir_of(p));
}

// host_radius: the parameter when given, else the collisions table's meta `host_radius` (SI or
// with a unit), else the parameter's default.
double host_radius(const RunContext& ctx, const Table& collisions, std::string& source) {
  auto it = collisions.meta.find(schemas::meta::kHostRadius);
  if (ctx.params().given("host_radius") || it == collisions.meta.end()) {
    source = ctx.params().given("host_radius") ? "given" : "default";
    return ctx.real("host_radius");
  }
  double R = 0;
  try {
    R = parse_si(it->second, dim::length);
  } catch (const UnitError& e) {
    throw Error("input 'collisions': meta host_radius = '" + it->second + "': " + e.what());
  }
  if (!(R > 0 && std::isfinite(R)))
    throw Error("input 'collisions': meta host_radius = '" + it->second +
                "' is outside the allowed range (0, inf) m");
  source = "the collisions table's meta host_radius";
  return R;
}

// The material of each colliding species (force_from: hertz_impact): species_materials, with
// the species "host" taking the host material unless listed.
std::map<std::string, Material> species_materials(const RunContext& ctx, const Pair& pair) {
  std::map<std::string, Material> out{{"host", pair.host}};
  const Value& v = ctx.value("species_materials");  // the core checked it is a mapping
  if (v.as_map().empty()) return out;
  const auto file = materials_file(ctx.params(), ctx.workflow_dir());
  const MaterialLibrary lib = MaterialLibrary::load(*file);
  for (const auto& [name, m] : v.as_map())
    out[name] = resolve_material(m, "species_materials." + name, lib);
  return out;
}

void run_guest_host(RunContext& ctx) {
  const Pair pair = *resolve_pair(ctx.params(), ctx.workflow_dir());
  const Table& collisions = ctx.table("collisions");
  schemas::meta::require_rows(collisions, "collisions");
  GuestHostInput in;
  in.guest = pair.guest;
  in.host = pair.host;
  in.guest_radius = ctx.real("guest_radius");
  std::string host_source;
  in.host_radius = host_radius(ctx, collisions, host_source);
  in.yield_stress = pair.yield_stress;
  in.yield_poisson = pair.yield_poisson;
  in.separation = ctx.real("vdw_separation");
  in.formulas = formulas(ctx.params());
  in.bins_per_decade = static_cast<int>(ctx.integer("bins_per_decade"));
  SelectedCollisions selected = select_collisions(collisions, pair_names(ctx.value("pairs")));
  // the load on the guest: the DEM's peak force, or the real-material Hertz impact force
  const bool rebuild = ctx.string("force_from") == "hertz_impact";
  RebuiltForces rebuilt;
  if (rebuild) {
    rebuilt = hertz_impact_forces(collisions, selected.rows, species_materials(ctx, pair));
    selected.force = &rebuilt.force;
  }
  LoadSharingInput share;
  share.shared = ctx.string("load_sharing") == "shared";
  share.coverage = coverage_levels(ctx.value("coverage"));
  share.host_deformation = ctx.boolean("host_deformation");
  share.seed = ctx.seed();
  share.host = pair.host;
  share.host_radius = in.host_radius;
  share.guest_radius = in.guest_radius;
  if (!(in.guest_radius < in.host_radius))
    throw InputError(ctx.value("guest_radius").where(),
                     "guest_radius: " + format_g(in.guest_radius) +
                         " m is not smaller than the host "
                         "radius " +
                         format_g(in.host_radius) + " m (" + host_source + "); allowed range (0, " +
                         format_g(in.host_radius) + ") m");
  const std::vector<GuestRow> guests =
      share_loads(collisions, selected.rows, *selected.force, share);
  auto tables = guest_host_tables(in, selected, guests, [&](double f) {
    ctx.progress(f, "guests");
    return !ctx.cancelled();
  });
  if (!tables) throw Cancelled();
  tables->bonds.meta["host_radius_source"] = host_source;
  tables->bonds.meta["yield_stress_source"] = pair.yield_label;
  tables->bonds.meta["pairs"] = join(pair_names(ctx.value("pairs")));
  tables->bonds.meta["load_sharing"] =
      share.shared ? "shared: the guests in the loaded disc of both surfaces (coverage levels " +
                         join(num_list(share.coverage)) +
                         ") and the guest being pressed share "
                         "the force; their number is Poisson-drawn per collision (seed " +
                         std::to_string(share.seed) + ")" +
                         (share.host_deformation ? "; the hosts' Hertz disc widens the loaded "
                                                   "disc where it is larger"
                                                 : "")
                   : "single: one guest carries the whole force (thesis sec. 4.4.1)";
  auto& meta = tables->bonds.meta;
  meta["force_from"] = ctx.string("force_from");
  if (rebuild) {
    meta["force_from"] +=
        ": the load is each collision's peak force rebuilt from its normal_velocity, reduced_mass "
        "and effective_radius by Hertz impact theory with the real moduli (Johnson 1985, eqs "
        "11.22-11.24); dem_force is the DEM's";
    meta["hertz_impact_moduli"] = rebuilt.moduli;
    meta["mean_dem_force"] = format_g(rebuilt.mean_dem, 10);
    meta["mean_rebuilt_force"] = format_g(rebuilt.mean_rebuilt, 10);
  }
  for (const char* k : {"contact_model", "time_step"})
    if (auto it = collisions.meta.find(k); it != collisions.meta.end())
      meta[std::string("dem_") + k] = it->second;
  for (const auto& w : tables->warnings) ctx.warn(w);
  ctx.set_output("bonds", std::move(tables->bonds));
  ctx.set_output("bond_summary", std::move(tables->summary));
  ctx.set_output("histograms", std::move(tables->histograms));
}

Component guest_host() {
  Component c;
  c.name = "impact.guest_host";
  c.version = "4";  // 3: load sharing, finite strain, auto, Y vs yield pressure vs hardness;
                    // 4: radii and densities in meta at full precision
  c.doc =
      "A guest riding on the host in each collision (thesis sec. 4.4.1): Rogers-Reed r_p, H_p from "
      "normal_velocity; Hertz, DMT, JKR, Maugis-Dugdale, Maugis-Pollock radii with "
      "max_normal_force as the load; vdW attraction of each vs a separation force. bonded_<t> = "
      "F_vdw_<t> > F_sep: hertz, dmt vs DMT; jkr vs JKR; md vs MD; mp, rp vs the larger of "
      "DMT and JKR (= DMT)";
  c.params = pair_params();
  c.params.push_back(Param::real("host_radius", dim::length,
                                 "Host radius; when omitted, the collisions table's meta "
                                 "host_radius (SI) if it has one, else 100 um")
                         .positive()
                         .def("100 um")
                         .binds("host.radius"));
  c.params.push_back(Param::real("vdw_separation", dim::length,
                                 "Gap z of the vdW force (eqs 4.46, 4.47), also the equilibrium "
                                 "separation z0 of the Tabor and Maugis parameters")
                         .above(0)
                         .at_most(10e-9)
                         .def("0.4 nm"));
  c.params.push_back(pairs_spec());
  c.params.push_back(
      Param::integer("bins_per_decade", "Histogram bins per decade").range(1, 100).def(10));
  c.params.push_back(
      Param::choice(
          "force_from", {"hertz_impact", "dem"},
          "The load on the guest: hertz_impact (default) rebuilds each collision's peak "
          "force from its impact speed, reduced mass and effective radius by Hertz "
          "impact theory with the real moduli, independent of the DEM's spring "
          "stiffness (docs/errata.md I40); dem takes the DEM's max_normal_force, as the thesis")
          .def("hertz_impact"));
  c.params.push_back(species_materials_spec());
  c.params.push_back(
      Param::choice("load_sharing", {"shared", "single"},
                    "shared (default): the guests between the hosts share each collision's force "
                    "(the loaded disc rho^2 < 4 R* r_g at each coverage level, Poisson-drawn); "
                    "single: one guest carries it all, as the thesis (sec. 4.4.1)")
          .def("shared"));
  c.params.push_back(coverage_spec());
  c.params.push_back(Param::boolean("host_deformation",
                                    "Let the hosts' own Hertz contact disc widen the loaded disc "
                                    "where it is larger than sqrt(4 R* r_g)")
                         .def(true));
  c.inputs = {Port::table("collisions", schemas::collisions(),
                          "Collision log; uses pair, normal_velocity, max_normal_force")};
  c.outputs = {
      Port::table("bonds", bonds_schema(), "One row per selected collision; meta: bonded_rule"),
      Port::table("bond_summary", bond_summary_schema(), "One row per theory"),
      Port::table("histograms", histograms_schema(),
                  "Distributions of thesis Figs 4.31-4.40, long format"),
  };
  c.validate = validate_guest_host;
  c.declare = declare_guest_host;
  c.run = run_guest_host;
  c.advise = [](const Params&, const std::map<std::string, Table>& declared) {
    return schemas::meta::advise_rows(declared, "collisions");
  };
  c.cache_extra = materials_text;  // the materials file joins the cache key
  return c;
}

Library make_library() {
  // The shared materials file is also the workflow's materials library (Library::record_files).
  return Library{"impact",
                 MAIC_VERSION_STRING,
                 {rogers_reed(), guest_host(), sticking_law()},
                 {{"materials", "materials/materials.yaml"}}};
}

}  // namespace

MAIC_PLUGIN(make_library)
