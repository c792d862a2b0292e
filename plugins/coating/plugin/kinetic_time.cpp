// coating.kinetic_time: a second coating-time estimate from the kinetic theory of granular
// gases (in the spirit of Singh et al. 2001): the host-host collision rate from the granular
// temperature and solid fraction (Enskog with Carnahan-Starling), and the mean Hertz patch of
// Maxwellian impacts at real-material stiffness. With a collisions table it also checks the
// DEM's own host-host count against the kinetic prediction.
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "engine/contact_area.hpp"
#include "engine/kinetic.hpp"
#include "maic/contact/elastic.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/granular_state.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/table_rows.hpp"
#include "maic/validity.hpp"
#include "plugin/collision_window.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"

namespace maic::coating_plugin {

namespace {

// The one row: the rate, the patch and the DEM check.
struct TermsRow {
  std::string source;
  std::int64_t slabs = 0;
  double solid_fraction = 0, granular_temperature = 0, g0 = 0, collision_frequency = 0,
         host_host_rate = 0, mean_patch_area = 0, coating_time = 0;
  std::int64_t dem_host_host = 0;
  double kinetic_host_host = 0, dem_over_kinetic = 0;
};

const TableRows<TermsRow>& terms_rows() {
  using T = TermsRow;
  static const TableRows<T> rows =
      TableRows<T>()
          .add("source", "1", "granular_state input or parameters", &T::source)
          .add("slabs", "1", "slabs with hosts", &T::slabs)
          .add("solid_fraction", "1", "host-weighted mean of all species", &T::solid_fraction)
          .add("granular_temperature", "m^2/s^2", "host-weighted mean", &T::granular_temperature)
          .add("g0", "1", "Carnahan-Starling contact value at that fraction", &T::g0)
          .add("collision_frequency", "1/s", "host-host collisions per host",
               &T::collision_frequency)
          .add("host_host_rate", "1/s", "host-host collisions per second", &T::host_host_rate)
          .add("mean_patch_area", "m^2", "<pi a^2> of Maxwellian Hertz impacts",
               &T::mean_patch_area)
          .add("coating_time", "s", "host_surface / (k rate <pi a^2>)", &T::coating_time)
          .add("dem_host_host", "1", "host-host rows of the collisions (-1: none)",
               &T::dem_host_host)
          .add("kinetic_host_host", "1", "rate * window: the kinetic count", &T::kinetic_host_host)
          .add("dem_over_kinetic", "1", "dem_host_host / kinetic_host_host", &T::dem_over_kinetic);
  return rows;
}

struct Bed {
  std::vector<coating::Slab> slabs;
  std::string source;
};

// Host slabs from a granular_state table: the hosts' n and T, g0 from the sum of every
// species' solid fraction in the same slab.
Bed bed_from_table(const Table& g, const std::string& host) {
  const auto& species = g.str("species");
  const auto& z = g.f64("z_low");
  const auto& V = g.f64("volume");
  const auto& n = g.f64("number_density");
  const auto& phi = g.f64("solid_fraction");
  const auto& T = g.f64("granular_temperature");
  std::map<double, double> total_phi;
  for (std::size_t i = 0; i < g.rows(); ++i) total_phi[z[i]] += phi[i];
  Bed bed;
  bed.source = "granular_state";
  for (std::size_t i = 0; i < g.rows(); ++i) {
    if (species[i] != host || !(n[i] > 0)) continue;
    if (!(V[i] > 0) || !(T[i] >= 0) || !std::isfinite(T[i]))
      throw Error("input 'granular_state': row " + std::to_string(i) +
                  " has volume <= 0 or a granular_temperature outside [0, inf) m^2/s^2");
    bed.slabs.push_back({V[i], n[i], T[i], total_phi[z[i]]});
  }
  if (bed.slabs.empty())
    throw Error("input 'granular_state' has no slab with " + host + " particles");
  return bed;
}

void run(RunContext& ctx) {
  const Params& p = ctx.params();
  const bool have_collisions = ctx.has_input("collisions");
  const std::string& host = p.string("host_species");
  std::optional<CollisionWindow> w;
  if (have_collisions) w = read_collision_window(ctx, ctx.table("collisions"), true);
  const double R = w ? w->host_radius : p.real("host_radius");
  if (!w && !p.given("host_count"))
    throw Error(
        "coating.kinetic_time needs the input 'collisions' wired (its meta gives the host "
        "count), or the parameter host_count given");
  const std::size_t hosts = w ? w->hosts : static_cast<std::size_t>(p.integer("host_count"));
  const double D = 2 * R;

  Bed bed;
  if (ctx.has_input("granular_state")) {
    bed = bed_from_table(ctx.table("granular_state"), host);
  } else {
    if (!p.given("solid_fraction") || !p.given("granular_temperature"))
      throw Error(
          "coating.kinetic_time needs the input 'granular_state' wired, or both "
          "parameters solid_fraction and granular_temperature given");
    const double phi = p.real("solid_fraction");
    const double n = phi / (std::numbers::pi / 6 * D * D * D);
    bed.slabs.push_back({static_cast<double>(hosts) / n, n, p.real("granular_temperature"), phi});
    bed.source = "parameters";
  }
  // Host-weighted means, for the table (the rate itself is summed slab by slab).
  double weight = 0, phi_mean = 0, T_mean = 0;
  for (const auto& s : bed.slabs) {
    const double N = s.volume * s.n;
    weight += N;
    phi_mean += N * s.solid_fraction;
    T_mean += N * s.T;
  }
  phi_mean /= weight;
  T_mean /= weight;
  // Enskog with the Carnahan-Starling g0 holds for a fluid: solid fraction below the hard-sphere
  // freezing point 0.494 (Hoover & Ree 1968); a denser slab is a packed bed, not a gas.
  const ValidRange fluid{0.0, 0.494, "1",
                         "Enskog / Carnahan-Starling fluid: below freezing, 0.494"};
  std::vector<double> phis;
  for (const auto& s : bed.slabs) phis.push_back(s.solid_fraction);
  const OutOfRange dense = count_out_of_range(fluid, phis);
  const std::string dense_msg = out_of_range_message("slabs' solid fractions are", dense, fluid);
  if (!dense_msg.empty()) ctx.warn(dense_msg);
  const double rate = coating::host_host_collision_rate(bed.slabs, D);
  const double in_bed = weight;  // hosts the slabs hold
  const double per_host = 2 * rate / in_bed;

  const double rho = p.real("host_density");
  const double m = rho * std::numbers::pi / 6 * D * D * D;
  const double E = p.real("host_youngs_modulus"), nu = p.real("host_poisson_ratio");
  const double E_star = contact::reduced_modulus(E, nu, E, nu);
  // The patch of the mean collision, weighted over the slabs' rates.
  double area = 0;
  for (const auto& s : bed.slabs) {
    const double slab_rate = coating::host_host_collision_rate({s}, D);
    area += slab_rate * coating::maxwellian_mean_patch_area(s.T, m / 2, R / 2, E_star);
  }
  area /= rate;
  if (!(rate > 0) || !(area > 0))
    throw Error(
        "coating.kinetic_time: the hosts' granular temperature is zero, so there are no "
        "collisions and the coating time would be infinite");
  const double surface = static_cast<double>(hosts) * std::numbers::pi * D * D;
  // Scale the bed's rate to all hosts when the slabs hold fewer (hosts outside the window).
  const double total_rate = per_host * static_cast<double>(hosts) / 2;
  const double k = coating::patch_surfaces(patch_count(p));
  const double t = surface / (k * total_rate * area);

  const std::int64_t dem = w ? static_cast<std::int64_t>(w->rows.size()) : -1;
  const double expected = w ? total_rate * w->window : NAN;
  Table terms =
      terms_rows().table({{bed.source, static_cast<std::int64_t>(bed.slabs.size()), phi_mean,
                           T_mean, coating::carnahan_starling_g0(phi_mean), per_host, total_rate,
                           area, t, dem, expected, w ? dem / expected : NAN}});
  if (w) terms.meta["inputs"] = describe(*w, ctx.table("collisions").rows());
  terms.meta["patch_count"] = p.string("patch_count");
  ctx.set_output("coating_time", Scalar{t, "s"});
  terms.meta["out_of_range:solid_fraction"] =
      dense_msg.empty() ? "0 of " + std::to_string(dense.total) + " outside " + range_text(fluid)
                        : dense_msg;
  ctx.set_output("terms", std::move(terms));
}

}  // namespace

Component kinetic_time() {
  Component c;
  c.name = "coating.kinetic_time";
  c.version = "1";
  c.doc =
      "Coating time from the kinetic theory of granular gases: Enskog host-host collision rate "
      "(Carnahan-Starling g0) at the measured granular temperature and solid fraction, times "
      "the mean Hertz patch of Maxwellian impacts; checks the DEM's host-host count";
  c.params = collision_window_params();
  for (auto& q : host_material_params()) c.params.push_back(std::move(q));
  c.params.push_back(patch_count_param());
  c.params.push_back(
      Param::real("host_density", dim::density, "Host density (PMMA, Table 3.1: 1190 kg/m^3)")
          .positive()
          .binds("host.material.density"));
  c.params.push_back(Param::real("solid_fraction", dim::none,
                                 "Solid fraction of the bed, when granular_state is not wired")
                         .above(0)
                         .below(0.6)
                         .optional());
  c.params.push_back(Param::real("granular_temperature", dim::velocity * dim::velocity,
                                 "Granular temperature of the hosts [m^2/s^2], when "
                                 "granular_state is not wired")
                         .positive()
                         .optional());
  c.inputs = {
      Port::table("collisions", schemas::collisions(),
                  "Collision log: the window, host count and radius, and the DEM's "
                  "host-host count to check"),
      Port::table("granular_state", schemas::granular_state(),
                  "Slabs of the bed: number density, solid fraction, granular temperature")};
  c.inputs[0].is_optional = true;
  c.inputs[1].is_optional = true;
  c.outputs = {Port::scalar("coating_time", dim::time, "Kinetic-theory coating time"),
               Port::table("terms", terms_rows().schema("coating_kinetic_terms", "one row"),
                           "The rate, the patch and the DEM check")};
  c.run = run;
  c.advise = [](const Params&, const std::map<std::string, Table>& declared) {
    return schemas::meta::advise_rows(declared, "collisions");
  };
  return c;
}

}  // namespace maic::coating_plugin
