// coating.alonso_quality: thesis sec. 4.4.2 (eqs 4.48-4.50) with gamma the per-host collision
// rate (ERRATA I38) and P_t either a constant (the thesis) or from the finer scales: the
// adhesion model's bonded collisions, of which those faster than the MD's critical sticking
// velocity do not transfer (engine/transfer.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <span>
#include <stdexcept>

#include "engine/alonso.hpp"
#include "engine/transfer.hpp"
#include "maic/record.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/table_rows.hpp"
#include "maic/validity.hpp"
#include "plugin/collision_window.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"
#include "plugin/range_checks.hpp"

namespace maic::coating_plugin {

namespace {

// One row per requested time.
struct QualityRow {
  double t = 0, Q = 0, N = 0, P_t = 0, gamma_t = 0, Q_hex = 0, Q_rnd = 0;
};

// Declared (the core checks each time), kept here for maic::reals.
const ParamSpec& times_spec() {
  static const ParamSpec s = times_param("Process times at which Q is reported",
                                         {Value("1 s"), Value("1 min"), Value("10 min"),
                                          Value("30 min"), Value("1 h"), Value("10 h")});
  return s;
}

const TableRows<QualityRow>& quality_rows() {
  static const TableRows<QualityRow> rows =
      TableRows<QualityRow>()
          .add("t", "s", "process time", &QualityRow::t)
          .add("Q", "1", "coating quality with N (thesis eq 4.50)", &QualityRow::Q)
          .add("N", "1", "guest sites per host used for Q", &QualityRow::N)
          .add("P_t", "1", "transfer probability per collision", &QualityRow::P_t)
          .add("gamma_t", "1/s", "host-host collisions per host per s", &QualityRow::gamma_t)
          .add("Q_hex", "1", "Q with N = N_hex (the slowest)", &QualityRow::Q_hex)
          .add("Q_rnd", "1", "Q with N = N_rnd (the fastest)", &QualityRow::Q_rnd);
  return rows;
}

// The one row: how P_t and N were obtained.
struct TransferRow {
  std::string mode, theory;
  std::int64_t collisions = 0, bonded = 0;
  double too_fast = 0, transferred = 0, P_t = 0, v_crit_min = 0, v_crit_max = 0, N_hex = 0,
         N_rnd = 0;
};

const TableRows<TransferRow>& transfer_rows() {
  static const TableRows<TransferRow> rows =
      TableRows<TransferRow>()
          .add("mode", "1", "model (bonds + v_crit) or constant", &TransferRow::mode)
          .add("theory", "1", "bonded_<theory> column used (model)", &TransferRow::theory)
          .add("collisions", "1", "rows of the bonds table (model)", &TransferRow::collisions)
          .add("bonded", "1", "of which bonded by the adhesion model", &TransferRow::bonded)
          .add("too_fast", "1", "bonded but expected faster than v_crit", &TransferRow::too_fast)
          .add("transferred", "1", "bonded and expected to stick", &TransferRow::transferred)
          .add("P_t", "1", "transfer probability", &TransferRow::P_t)
          .add("v_crit_min", "m/s", "lowest critical velocity used (NaN: none)",
               &TransferRow::v_crit_min)
          .add("v_crit_max", "m/s", "highest critical velocity used", &TransferRow::v_crit_max)
          .add("N_hex", "1", "hexagonal guest sites (eq 4.48)", &TransferRow::N_hex)
          .add("N_rnd", "1", "random guest sites (eq 4.49)", &TransferRow::N_rnd);
  return rows;
}

struct TransferResult {
  coating::Transfer t;
  std::string mode, theory;
  double vmin = NAN, vmax = NAN;
  std::vector<std::pair<std::string, std::string>> ranges;  // quantity, out-of-range count
};

TransferResult transfer(RunContext& ctx) {
  TransferResult r;
  r.mode = ctx.string("transfer");
  r.theory = ctx.string("theory");
  if (r.mode == "constant") {
    r.t.probability = ctx.real("transfer_probability");
    r.theory = "";
    return r;
  }
  if (!ctx.has_input("bonds"))
    throw Error(
        "transfer: model needs the input 'bonds' wired (impact.guest_host's bonds, "
        "e.g. inputs: {bonds: adhesion.bonds}); or set transfer: constant with "
        "transfer_probability");
  const Table& all_bonds = ctx.table("bonds");
  const std::string column = "bonded_" + r.theory;
  if (!all_bonds.has(column))
    throw Error("input 'bonds' has no column '" + column + "' (theory: " + r.theory + ")");
  // Alonso's model has one guest per collision carrying the whole force: the bonds at coverage 0
  // (impact.guest_host's load sharing with no other guest in the gap, or load_sharing: single).
  std::vector<std::string> cols = {"normal_velocity", column};
  const std::string a = r.theory == "rp" ? "H_p" : "a_" + r.theory;
  if (all_bonds.has(a)) cols.push_back(a);
  const Table bonds = rows_at_coverage(all_bonds, 0.0, cols);
  std::vector<double> v_crit;
  if (ctx.has_input("critical_velocity")) {
    v_crit = ctx.table("critical_velocity").f64("v_crit");
    for (std::size_t i = 0; i < v_crit.size(); ++i)
      if (!(v_crit[i] > 0) || !std::isfinite(v_crit[i]))
        throw Error("input 'critical_velocity': v_crit[" + std::to_string(i) + "] = " +
                    format_short(v_crit[i]) + " m/s is outside the allowed range (0, inf) m/s");
    if (v_crit.empty()) throw Error("input 'critical_velocity' has no rows");
    r.vmin = *std::min_element(v_crit.begin(), v_crit.end());
    r.vmax = *std::max_element(v_crit.begin(), v_crit.end());
  } else {
    ctx.warn(
        "critical_velocity is not wired: every bonded collision transfers (no MD "
        "sticking criterion)");
  }
  if (bonds.rows() == 0)
    throw Error(
        "input 'bonds' has no rows: the adhesion model evaluated no host-host "
        "collisions, so P_t is undefined");
  r.t = coating::transfer_probability(bonds.i64(column), bonds.f64("normal_velocity"), v_crit);
  r.ranges = check_ranges(ctx, bonds, r.theory, ctx.real("guest_diameter"));
  return r;
}

void run(RunContext& ctx) {
  const Table& collisions = ctx.table("collisions");
  const CollisionWindow w = read_collision_window(ctx, collisions);
  const double d = ctx.real("guest_diameter"), D = 2 * w.host_radius;
  if (!(d < D))
    throw Error("guest_diameter = " + format_short(d) +
                " m is not smaller than the host diameter " + format_short(D) + " m (" +
                w.radius_source + "): allowed range (0, " + format_short(D) + ") m");
  const double hex = coating::sites_hexagonal(D, d);
  const double rnd = coating::sites_random(hex, ctx.real("lambda"));
  const std::string& sites = ctx.string("sites");
  const double N = sites == "hex" ? hex : sites == "rnd" ? rnd : (hex + rnd) / 2;
  const double gamma = coating::per_host_collision_rate(w.rows.size(), w.hosts, w.window);
  const TransferResult tr = transfer(ctx);
  const double P = tr.t.probability;

  std::vector<QualityRow> rows;
  for (double ti : reals(times_spec(), ctx.value("times")))
    rows.push_back({ti, coating::alonso_quality(P, gamma, ti, N), N, P, gamma,
                    coating::alonso_quality(P, gamma, ti, hex),
                    coating::alonso_quality(P, gamma, ti, rnd)});
  Table quality = quality_rows().table(rows);
  quality.meta["inputs"] = describe(w, collisions.rows());
  quality.meta["gamma_t"] =
      "2 n_hh / (hosts * window): collisions per host per second (docs/errata.md I38)";
  quality.meta["sites"] =
      sites + " (N_hex " + format_short(hex) + ", N_rnd " + format_short(rnd) + ")";

  Table info =
      transfer_rows().table({{tr.mode, tr.theory, static_cast<std::int64_t>(tr.t.collisions),
                              static_cast<std::int64_t>(tr.t.bonded), tr.t.too_fast,
                              tr.t.transferred, P, tr.vmin, tr.vmax, hex, rnd}});
  for (const auto& [q, msg] : tr.ranges) info.meta["out_of_range:" + q] = msg;
  info.meta["rule"] =
      "model: a bonds row transfers when bonded_<theory> = 1, weighted by the fraction of the "
      "critical_velocity rows with normal_velocity <= v_crit; P_t = transferred / rows";
  ctx.set_output("quality", std::move(quality));
  ctx.set_output("transfer", std::move(info));
}

// Before the run: a guest far outside the particle sizes behind the sticking criterion.
std::vector<std::string> advise(const Params& p, const std::map<std::string, Table>& declared) {
  std::vector<std::string> out = schemas::meta::advise_rows(declared, "collisions");
  auto it = declared.find("critical_velocity");
  if (it == declared.end() || p.string("transfer") != "model") return out;
  if (auto range = valid_range(it->second, "diameter")) {
    const double d = p.real("guest_diameter");
    const std::string msg = out_of_range_message(
        "guest diameters (guest_diameter) are, for the MD's sticking criterion,",
        count_out_of_range(*range, std::span<const double>(&d, 1)), *range);
    if (!msg.empty()) out.push_back(msg);
  }
  return out;
}

}  // namespace

Component alonso_quality() {
  Component c;
  c.name = "coating.alonso_quality";
  c.version = "1";
  c.doc =
      "Coating quality Q(t) = 1 - exp(-2 P_t gamma_t t / N) (Alonso; thesis eqs 4.48-4.50) with "
      "gamma_t the per-host host-host collision rate and P_t from the adhesion model's bonds "
      "and the MD critical velocity (transfer: model) or a constant";
  c.params = collision_window_params();
  c.params.push_back(Param::real("guest_diameter", dim::length,
                                 "Guest diameter d in eq 4.48 (thesis: 200 nm alumina)")
                         .positive()
                         .def("200 nm")
                         .binds("guest.radius", 2.0));
  c.params.push_back(Param::real("lambda", dim::none,
                                 "Spacing ratio of random to hexagonal packing, N_rnd = N_hex / "
                                 "lambda^2 (eq 4.49)")
                         .above(1)
                         .at_most(4.0 / 3.0)
                         .def(4.0 / 3.0));
  c.params.push_back(Param::choice("sites", {"mean", "hex", "rnd"},
                                   "N used for Q: the mean of N_hex and N_rnd (the thesis), or "
                                   "either bound")
                         .def("mean"));
  c.params.push_back(Param::choice("transfer", {"model", "constant"},
                                   "P_t from the bonds and v_crit inputs (model) or the "
                                   "transfer_probability parameter (constant, the thesis)")
                         .def("model"));
  c.params.push_back(Param::real("transfer_probability", dim::none, "P_t when transfer: constant")
                         .range(0, 1)
                         .def(0.5));
  c.params.push_back(Param::choice("theory", {"hertz", "dmt", "jkr", "md", "mp", "rp", "auto"},
                                   "Which bonded_<theory> column of the bonds table decides a "
                                   "bond (rp: Rogers-Reed, the thesis's 15 %)")
                         .def("rp"));
  c.params.push_back(times_spec());
  c.inputs = {
      Port::table("collisions", schemas::collisions(),
                  "Collision log; its host-host rows give gamma_t"),
      Port::table("bonds",
                  Schema{"bonds",
                         {{"normal_velocity", ColumnType::Float64, "m/s", "impact speed"}},
                         "impact.guest_host bonds"},
                  "impact.guest_host's bonds: normal_velocity and bonded_<theory> per collision"),
      Port::table("critical_velocity", schemas::critical_velocity(),
                  "md.critical_velocity: v_crit of the sampled geometries")
          .joins(),  // a sweep over the geometries is the point
  };
  c.inputs[1].is_optional = true;
  c.inputs[2].is_optional = true;
  c.outputs = {
      Port::table("quality", quality_rows().schema("coating_quality", "one row per requested time"),
                  "Q at each requested time"),
      Port::table(
          "transfer",
          transfer_rows().schema("coating_transfer", "one row: how P_t and N were obtained"),
          "How P_t and N were obtained")};
  c.advise = advise;
  c.run = run;
  return c;
}

}  // namespace maic::coating_plugin
