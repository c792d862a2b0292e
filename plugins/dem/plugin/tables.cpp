// The dem.device output tables, built from the engine's collision log and diagnostic samples.
#include "plugin/tables.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/diagnostics.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/granular_state.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/table_rows.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

// One collisions row: the shared columns, dem.device's own, and the two bodies (SI).
struct Collision : schemas::Collision, schemas::CollisionBodies {
  double rebound_velocity = 0;
  std::int64_t id_1 = 0, id_2 = 0;
};

const TableRows<Collision>& collision_rows() {
  static const TableRows<Collision> rows =
      TableRows<Collision>()
          .add(schemas::collision_rows())
          .add("rebound_velocity", "m/s", "separation speed along the normal at the end",
               &Collision::rebound_velocity)
          .add("id_1", "1", "first particle", &Collision::id_1)
          .add("id_2", "1", "second particle, -1 for a wall", &Collision::id_2)
          .add(schemas::collision_body_rows());
  return rows;
}

struct CountRow {
  std::string pair;
  std::int64_t count = 0;
};

const TableRows<CountRow>& count_rows() {
  static const TableRows<CountRow> rows =
      TableRows<CountRow>()
          .add("pair", "1", "species pair", &CountRow::pair)
          .add("count", "1", "collisions starting in the window", &CountRow::count);
  return rows;
}

struct DensityRow {
  double time = 0;
  std::string species;
  std::int64_t cell = 0;
  double fraction = 0;
};

const TableRows<DensityRow>& density_rows() {
  static const TableRows<DensityRow> rows =
      TableRows<DensityRow>()
          .add("time", "s", "sample time", &DensityRow::time)
          .add("species", "1", "species name", &DensityRow::species)
          .add("cell", "1", "horizontal cell, 0 at the bottom", &DensityRow::cell)
          .add("fraction", "1", "fraction of the species in the cell", &DensityRow::fraction);
  return rows;
}

struct SpeedRow {
  double time = 0;
  std::string species;
  double translational = 0, rotational = 0;
};

const TableRows<SpeedRow>& speed_rows() {
  static const TableRows<SpeedRow> rows =
      TableRows<SpeedRow>()
          .add("time", "s", "sample time", &SpeedRow::time)
          .add("species", "1", "species name", &SpeedRow::species)
          .add("translational", "m/s", "mean |v|", &SpeedRow::translational)
          .add("rotational", "rad/s", "mean |omega|", &SpeedRow::rotational);
  return rows;
}

struct BinRow {
  double time = 0;
  std::string species;
  std::int64_t bin = 0;
  double v_low = 0, v_high = 0;
  std::int64_t v_count = 0;
  double w_low = 0, w_high = 0;
  std::int64_t w_count = 0;
};

const TableRows<BinRow>& bin_rows() {
  static const TableRows<BinRow> rows =
      TableRows<BinRow>()
          .add("time", "s", "histogram time", &BinRow::time)
          .add("species", "1", "species name", &BinRow::species)
          .add("bin", "1", "bin index, 0 from zero speed", &BinRow::bin)
          .add("translational_lower", "m/s", "lower edge of the |v| bin", &BinRow::v_low)
          .add("translational_upper", "m/s", "upper edge (inf: open last bin)", &BinRow::v_high)
          .add("translational_count", "1", "particles with |v| in the bin", &BinRow::v_count)
          .add("rotational_lower", "rad/s", "lower edge of the |omega| bin", &BinRow::w_low)
          .add("rotational_upper", "rad/s", "upper edge (inf: open last bin)", &BinRow::w_high)
          .add("rotational_count", "1", "particles with |omega| in the bin", &BinRow::w_count);
  return rows;
}

}  // namespace

std::string window_text(const Window& w) {
  std::string s = "[";
  s += format_g(w.t0 - w.t_on);
  s += ", ";
  s += format_g(w.t1 - w.t_on);
  s += ") s after the field is switched on (t_start)";
  return s;
}

Table collision_rows_table(const std::vector<dem::CollisionRecord>& records, const Window& w) {
  std::vector<Collision> rows;
  for (const auto& r : records) {
    if (r.t_start < w.t0 || r.t_start >= w.t1) continue;
    Collision& c = rows.emplace_back();
    c.pair = r.pair_type;
    c.t_start = r.t_start - w.t_on;
    c.duration = r.duration;
    c.normal_velocity = r.normal_velocity;
    c.max_normal_force = r.max_normal_force;
    c.max_overlap = r.max_overlap;
    c.max_tangential_force = r.max_tangential_force;
    c.rebound_velocity = r.rebound_velocity;
    c.id_1 = r.i;
    c.id_2 = r.j;
    c.reduced_mass = r.reduced_mass;
    c.effective_radius = r.effective_radius;
  }
  return collision_rows().table(rows);
}

Table collisions_table(const dem::System& sys, const Window& w, const Params& p) {
  Table t = collision_rows_table(sys.collisions(), w);
  const auto& e = sys.params();
  const dem::NormalModelInfo& model = dem::normal_model_info(e.model);
  t.meta["contact_model"] = p.string("contact_model");
  t.meta["time_step"] = format_g(e.dt) + " s" +
                        (p.real("time_step") == 0.0 ? " (automatic: collision time / 25)" : "");
  t.meta["stiffness_scale"] = format_g(p.real("stiffness_scale"));
  t.meta["window"] = window_text(w);
  t.meta["settle"] = format_g(w.t_on) + " s (field off, before t = 0)";
  t.meta["id_2"] = "-1 for a wall";
  for (const auto& s : e.species) {
    if (model.takes_stiffness)
      t.meta["stiffness_" + s.name] = format_g(s.material.kn) + " N/m";
    else
      t.meta["youngs_modulus_" + s.name] = format_g(s.material.youngs) + " Pa";
  }
  if (model.takes_stiffness)
    t.meta["stiffness_wall"] = format_g(e.wall.kn) + " N/m";
  else
    t.meta["youngs_modulus_wall"] = format_g(e.wall.youngs) + " Pa";
  // The values each pair's contacts used (after the mixing rules and the `pairs` overrides).
  const int ns = static_cast<int>(e.species.size());
  for (int a = 0; a < ns; ++a)
    for (int b = -1; b < ns; ++b) {
      if (b >= 0 && b < a) continue;
      const dem::PairCoeffs& c = sys.pair_coeffs(a, b);
      std::string v =
          "restitution " + format_g(c.restitution) + ", friction " + format_g(c.friction);
      v += ", " + std::string(model.stiffness_label) + " " + format_g(model.stiffness(c)) + " " +
           std::string(model.stiffness_unit);
      v += ", collision time " + format_g(c.collision_time) + " s";
      t.meta["contact_" + sys.pair_type(a, b)] = v;
    }
  // host_radius for impact.guest_host: the radius of a species named "host", if any
  for (const auto& s : e.species)
    if (s.name == "host")
      schemas::meta::set_quantity(t, schemas::meta::kHostRadius, s.radius, dim::length);
  // For the consumers of the table (coating.*): the window's length and the species counts.
  schemas::meta::set_quantity(t, schemas::meta::kWindowDuration, w.t1 - w.t0, dim::time);
  std::vector<long> count(e.species.size(), 0);
  for (int i = 0; i < sys.size(); ++i) ++count[static_cast<std::size_t>(sys.species_of(i))];
  for (std::size_t k = 0; k < e.species.size(); ++k)
    t.meta[schemas::meta::count_key(e.species[k].name)] = std::to_string(count[k]);
  return t;
}

Table collision_counts_table(const dem::System& sys, const Window& w) {
  return collision_counts_table(sys.collision_counts(w.t0, w.t1), w);
}

Table collision_counts_table(const std::map<std::string, long>& counts, const Window& w) {
  std::vector<CountRow> rows;
  for (const auto& [k, v] : counts) rows.push_back({k, v});
  Table t = count_rows().table(rows);
  t.meta["window"] = window_text(w);
  t.meta["settle"] = format_g(w.t_on) + " s (field off, before t = 0)";
  return t;
}

Table number_density_table(const std::vector<dem::Species>& species,
                           const std::vector<dem::DiagnosticSample>& samples, int ncells) {
  std::vector<DensityRow> rows;
  for (const auto& d : samples)
    for (std::size_t k = 0; k < species.size(); ++k)
      for (std::size_t c = 0; c < d.number_density[k].size(); ++c)
        rows.push_back(
            {d.t, species[k].name, static_cast<std::int64_t>(c), d.number_density[k][c]});
  Table dens = density_rows().table(rows);
  dens.meta["cells"] = std::to_string(ncells) + " horizontal slabs along z, cell 0 at the bottom";
  return dens;
}

Table mean_speeds_table(const std::vector<dem::Species>& species,
                        const std::vector<dem::DiagnosticSample>& samples) {
  std::vector<SpeedRow> rows;
  for (const auto& d : samples)
    for (std::size_t k = 0; k < species.size(); ++k)
      rows.push_back({d.t, species[k].name, d.mean_speed[k], d.mean_omega[k]});
  return speed_rows().table(rows);
}

Table speed_distributions_table(const std::vector<dem::Species>& species,
                                const std::vector<SpeedSnapshot>& snaps, int bins, double v_top,
                                double w_top) {
  auto top_of = [&](std::size_t s, bool rot, double given) {
    if (given > 0.0) return given;
    double m = 0.0;
    for (const auto& sn : snaps)
      for (double x : rot ? sn.w[s] : sn.v[s]) m = std::max(m, x);
    return m > 0.0 ? m : 1.0;
  };
  std::vector<BinRow> rows;
  for (std::size_t s = 0; s < species.size(); ++s) {
    const double vt = top_of(s, false, v_top), wt = top_of(s, true, w_top);
    for (const auto& sn : snaps) {
      const dem::Histogram hv = dem::histogram(sn.v[s], bins, vt, v_top > 0.0);
      const dem::Histogram hw = dem::histogram(sn.w[s], bins, wt, w_top > 0.0);
      for (int k = 0; k < bins; ++k)
        rows.push_back({sn.t, species[s].name, k, hv.edges[k], hv.edges[k + 1], hv.counts[k],
                        hw.edges[k], hw.edges[k + 1], hw.counts[k]});
    }
  }
  Table d = bin_rows().table(rows);
  d.meta["bins"] = std::to_string(bins) + " equal bins from 0 per species and time";
  return d;
}

Table granular_state_table(const std::vector<dem::Species>& species,
                           const dem::GranularStateAverage& avg, const Window& w) {
  std::vector<schemas::GranularSlab> rows;
  for (const auto& r : avg.rows())
    rows.push_back({species[static_cast<std::size_t>(r.species)].name, r.z_low, r.z_high, r.volume,
                    r.number_density, r.solid_fraction, r.granular_temperature});
  Table t = schemas::granular_state_rows().table(rows);
  t.meta["window"] = window_text(w);
  t.meta["samples"] = std::to_string(avg.samples());
  return t;
}

Schema counts_schema() {
  return count_rows().schema("collision_counts",
                             "collisions per pair type in the statistics window");
}

Schema density_schema() {
  return density_rows().schema("number_density",
                               "number density evolution (thesis Figs 4.2-4.6), long format");
}

Schema speeds_schema() {
  return speed_rows().schema("mean_speeds", "mean speeds (thesis Figs 4.14, 4.20, 4.21)");
}

Schema distributions_schema() {
  return bin_rows().schema("speed_distributions",
                           "speed histograms per species (thesis Figs 4.22-4.26)");
}

}  // namespace maic::dem_plugin
