// The dem.device output tables, built from the engine's collision log and diagnostic samples.
#include "plugin/tables.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/diagnostics.hpp"
#include "maic/schemas/meta.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

std::string window_text(const Window& w) {
  std::string s = "[";
  s += format_g(w.t0 - w.t_on);
  s += ", ";
  s += format_g(w.t1 - w.t_on);
  s += ") s after the field is switched on (t_start)";
  return s;
}

Table collisions_table(const dem::System& sys, const Window& w, const Params& p) {
  std::vector<std::string> pair;
  std::vector<double> ts, dur, vn, fn, ov, ft, vr, mr, re;
  std::vector<std::int64_t> id1, id2;
  for (const auto& r : sys.collisions()) {
    if (r.t_start < w.t0 || r.t_start >= w.t1) continue;
    pair.push_back(r.pair_type);
    ts.push_back(r.t_start - w.t_on);
    dur.push_back(r.duration);
    vn.push_back(r.normal_velocity);
    fn.push_back(r.max_normal_force);
    ov.push_back(r.max_overlap);
    ft.push_back(r.max_tangential_force);
    vr.push_back(r.rebound_velocity);
    id1.push_back(r.i);
    id2.push_back(r.j);
    mr.push_back(r.reduced_mass);
    re.push_back(r.effective_radius);
  }
  Table t;
  t.add("pair", std::move(pair))
      .add("t_start", "s", std::move(ts))
      .add("duration", "s", std::move(dur))
      .add("normal_velocity", "m/s", std::move(vn))
      .add("max_normal_force", "N", std::move(fn))
      .add("max_overlap", "m", std::move(ov))
      .add("max_tangential_force", "N", std::move(ft))
      .add("rebound_velocity", "m/s", std::move(vr))
      .add("id_1", "1", std::move(id1))
      .add("id_2", "1", std::move(id2))
      .add("reduced_mass", "kg", std::move(mr))
      .add("effective_radius", "m", std::move(re));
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
  std::vector<std::string> pairs;
  std::vector<std::int64_t> n;
  for (const auto& [k, v] : sys.collision_counts(w.t0, w.t1)) {
    pairs.push_back(k);
    n.push_back(v);
  }
  Table t;
  t.add("pair", std::move(pairs)).add("count", "1", std::move(n));
  t.meta["window"] = window_text(w);
  t.meta["settle"] = format_g(w.t_on) + " s (field off, before t = 0)";
  return t;
}

Table number_density_table(const std::vector<dem::Species>& species,
                           const std::vector<dem::DiagnosticSample>& samples, int ncells) {
  std::vector<double> t, f;
  std::vector<std::string> s;
  std::vector<std::int64_t> cell;
  for (const auto& d : samples)
    for (std::size_t k = 0; k < species.size(); ++k)
      for (std::size_t c = 0; c < d.number_density[k].size(); ++c) {
        t.push_back(d.t);
        s.push_back(species[k].name);
        cell.push_back(static_cast<std::int64_t>(c));
        f.push_back(d.number_density[k][c]);
      }
  Table dens;
  dens.add("time", "s", std::move(t))
      .add("species", std::move(s))
      .add("cell", "1", std::move(cell))
      .add("fraction", "1", std::move(f));
  dens.meta["cells"] = std::to_string(ncells) + " horizontal slabs along z, cell 0 at the bottom";
  return dens;
}

Table mean_speeds_table(const std::vector<dem::Species>& species,
                        const std::vector<dem::DiagnosticSample>& samples) {
  std::vector<double> ts, vt, vr;
  std::vector<std::string> ss;
  for (const auto& d : samples)
    for (std::size_t k = 0; k < species.size(); ++k) {
      ts.push_back(d.t);
      ss.push_back(species[k].name);
      vt.push_back(d.mean_speed[k]);
      vr.push_back(d.mean_omega[k]);
    }
  Table speeds;
  speeds.add("time", "s", std::move(ts))
      .add("species", std::move(ss))
      .add("translational", "m/s", std::move(vt))
      .add("rotational", "rad/s", std::move(vr));
  return speeds;
}

Table speed_distributions_table(const std::vector<dem::Species>& species,
                                const std::vector<SpeedSnapshot>& snaps, int bins, double v_top,
                                double w_top) {
  std::vector<double> t, vlo, vhi, wlo, whi;
  std::vector<std::string> name;
  std::vector<std::int64_t> bin, vn, wn;
  auto top_of = [&](std::size_t s, bool rot, double given) {
    if (given > 0.0) return given;
    double m = 0.0;
    for (const auto& sn : snaps)
      for (double x : rot ? sn.w[s] : sn.v[s]) m = std::max(m, x);
    return m > 0.0 ? m : 1.0;
  };
  for (std::size_t s = 0; s < species.size(); ++s) {
    const double vt = top_of(s, false, v_top), wt = top_of(s, true, w_top);
    for (const auto& sn : snaps) {
      const dem::Histogram hv = dem::histogram(sn.v[s], bins, vt, v_top > 0.0);
      const dem::Histogram hw = dem::histogram(sn.w[s], bins, wt, w_top > 0.0);
      for (int k = 0; k < bins; ++k) {
        t.push_back(sn.t);
        name.push_back(species[s].name);
        bin.push_back(k);
        vlo.push_back(hv.edges[k]);
        vhi.push_back(hv.edges[k + 1]);
        vn.push_back(hv.counts[k]);
        wlo.push_back(hw.edges[k]);
        whi.push_back(hw.edges[k + 1]);
        wn.push_back(hw.counts[k]);
      }
    }
  }
  Table d;
  d.add("time", "s", std::move(t))
      .add("species", std::move(name))
      .add("bin", "1", std::move(bin))
      .add("translational_lower", "m/s", std::move(vlo))
      .add("translational_upper", "m/s", std::move(vhi))
      .add("translational_count", "1", std::move(vn))
      .add("rotational_lower", "rad/s", std::move(wlo))
      .add("rotational_upper", "rad/s", std::move(whi))
      .add("rotational_count", "1", std::move(wn));
  d.meta["bins"] = std::to_string(bins) + " equal bins from 0 per species and time";
  return d;
}

Table granular_state_table(const std::vector<dem::Species>& species,
                           const dem::GranularStateAverage& avg, const Window& w) {
  std::vector<std::string> name;
  std::vector<double> zl, zh, vol, n, phi, T;
  for (const auto& r : avg.rows()) {
    name.push_back(species[static_cast<std::size_t>(r.species)].name);
    zl.push_back(r.z_low);
    zh.push_back(r.z_high);
    vol.push_back(r.volume);
    n.push_back(r.number_density);
    phi.push_back(r.solid_fraction);
    T.push_back(r.granular_temperature);
  }
  Table t;
  t.add("species", std::move(name))
      .add("z_low", "m", std::move(zl))
      .add("z_high", "m", std::move(zh))
      .add("volume", "m^3", std::move(vol))
      .add("number_density", "m^-3", std::move(n))
      .add("solid_fraction", "1", std::move(phi))
      .add("granular_temperature", "m^2/s^2", std::move(T));
  t.meta["window"] = window_text(w);
  t.meta["samples"] = std::to_string(avg.samples());
  return t;
}

Schema counts_schema() {
  return Schema{"collision_counts",
                {{"pair", ColumnType::String, "1", "species pair"},
                 {"count", ColumnType::Int64, "1", "collisions starting in the window"}},
                "collisions per pair type in the statistics window"};
}

Schema density_schema() {
  return Schema{"number_density",
                {{"time", ColumnType::Float64, "s", "sample time"},
                 {"species", ColumnType::String, "1", "species name"},
                 {"cell", ColumnType::Int64, "1", "horizontal cell, 0 at the bottom"},
                 {"fraction", ColumnType::Float64, "1", "fraction of the species in the cell"}},
                "number density evolution (thesis Figs 4.2-4.6), long format"};
}

Schema speeds_schema() {
  return Schema{"mean_speeds",
                {{"time", ColumnType::Float64, "s", "sample time"},
                 {"species", ColumnType::String, "1", "species name"},
                 {"translational", ColumnType::Float64, "m/s", "mean |v|"},
                 {"rotational", ColumnType::Float64, "rad/s", "mean |omega|"}},
                "mean speeds (thesis Figs 4.14, 4.20, 4.21)"};
}

Schema distributions_schema() {
  return Schema{
      "speed_distributions",
      {{"time", ColumnType::Float64, "s", "histogram time"},
       {"species", ColumnType::String, "1", "species name"},
       {"bin", ColumnType::Int64, "1", "bin index, 0 from zero speed"},
       {"translational_lower", ColumnType::Float64, "m/s", "lower edge of the |v| bin"},
       {"translational_upper", ColumnType::Float64, "m/s", "upper edge (inf: open last bin)"},
       {"translational_count", ColumnType::Int64, "1", "particles with |v| in the bin"},
       {"rotational_lower", ColumnType::Float64, "rad/s", "lower edge of the |omega| bin"},
       {"rotational_upper", ColumnType::Float64, "rad/s", "upper edge (inf: open last bin)"},
       {"rotational_count", ColumnType::Int64, "1", "particles with |omega| in the bin"}},
      "speed histograms per species (thesis Figs 4.22-4.26)"};
}

}  // namespace maic::dem_plugin
