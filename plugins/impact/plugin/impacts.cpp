#include "plugin/impacts.hpp"

#include <cmath>
#include <limits>

#include "maic/table_rows.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {

using namespace maic::impact;

namespace {

// The one row: the engine's result and what the table adds to it.
struct ImpactRow : RogersReedResult {
  double velocity = 0, work_of_adhesion = 0;
  double two_alpha = 0, impacts_arc = 0, impacts_area = 0;  // rogers_reed_coverage's
};

void add_energy_columns(TableRows<ImpactRow>& t) {
  t.add("velocity", "m/s", "normal impact velocity v", &ImpactRow::velocity)
      .add("psi", "m/s", "limiting elastic velocity (eq 3.1 corrected)", &ImpactRow::psi)
      .add("h_e", "m", "approach of the centres at first yield (eq 3.3)", &ImpactRow::h_e)
      .add("Q_e", "J", "elastic energy in the annulus, m psi^2/2", &ImpactRow::Q_e)
      .add("Q_p", "J", "energy dissipated in plastic deformation", &ImpactRow::Q_p)
      .add("Q_pe", "J", "elastic energy stored in the plastic zone", &ImpactRow::Q_pe)
      .add("r_p", "m", "projected radius of the plastic zone", &ImpactRow::r_p)
      .add("H_p", "m", "depth of permanent deformation", &ImpactRow::H_p)
      .add("P1", "N", "JKR apparent Hertz load (eq 3.9 with its '+')", &ImpactRow::P1)
      .add("U_M", "J", "JKR load energy P0 delta (eq 3.7)", &ImpactRow::U_M)
      .add("U_S", "J", "JKR surface energy w pi a^2 (eq 3.8)", &ImpactRow::U_S)
      .add("U_T", "J", "the thesis's total adhesive energy U_M + U_S", &ImpactRow::U_T);
}

void add_constant_columns(TableRows<ImpactRow>& t) {
  t.add("k1", "m^2/N", "guest (1 - nu^2)/(pi E)", &ImpactRow::k1)
      .add("k2", "m^2/N", "host (1 - nu^2)/(pi E)", &ImpactRow::k2)
      .add("K", "Pa", "4/(3 pi (k1 + k2)), used in both modes", &ImpactRow::K)
      .add("k1_printed", "m^2/N", "guest (1 - nu)/(pi E) as printed (reported only)",
           &ImpactRow::k1_printed)
      .add("k2_printed", "m^2/N", "host (1 - nu)/(pi E) as printed (reported only)",
           &ImpactRow::k2_printed)
      .add("K_printed", "Pa", "K from the printed k (reported only)", &ImpactRow::K_printed)
      .add("R_C", "m", "effective radius R1 R2/(R1 + R2)", &ImpactRow::R_C)
      .add("m", "kg", "guest mass in the energy balance (thesis: 3 digits)", &ImpactRow::m)
      .add("P0", "N", "external load", &ImpactRow::P0)
      .add("work_of_adhesion", "J/m^2", "Dupre w (the thesis's Delta gamma)",
           &ImpactRow::work_of_adhesion);
}

void add_validity_columns(TableRows<ImpactRow>& t) {
  t.add("elastic", "1", "1 when v < psi", &ImpactRow::elastic)
      .add("valid", "1", "1 when H_p < guest radius (small deformation)", &ImpactRow::valid)
      .add("H_p_over_R", "1", "H_p / guest radius", &ImpactRow::H_p_over_R)
      .add("two_alpha", "1", "angle subtended by the plastic zone at the host centre [rad]",
           &ImpactRow::two_alpha)
      .add("coverage_impacts_arc", "1",
           "impacts for the coverage, thesis arc count (inf when r_p = 0)", &ImpactRow::impacts_arc)
      .add("coverage_impacts_area", "1", "impacts for the coverage, area count (inf when r_p = 0)",
           &ImpactRow::impacts_area);
}

const TableRows<ImpactRow>& impact_rows() {
  static const TableRows<ImpactRow> rows = [] {
    TableRows<ImpactRow> t;
    add_energy_columns(t);
    add_constant_columns(t);
    add_validity_columns(t);
    return t;
  }();
  return rows;
}

}  // namespace

Schema impacts_schema() {
  return impact_rows().schema(
      "impacts",
      "one Rogers-Reed impact of a guest on a host, with the JKR energies of the adhered guest");
}

ImpactsTable impacts_table(const RogersReedInput& in, double coverage, const ImpactLabels& labels) {
  ImpactRow row;
  static_cast<RogersReedResult&>(row) = rogers_reed(in);
  const RogersReedResult& r = row;
  const bool thesis = in.formulas == RogersReedInput::Formulas::thesis;
  row.velocity = in.velocity;
  row.work_of_adhesion = in.work_of_adhesion;
  row.impacts_arc = row.impacts_area = std::numeric_limits<double>::infinity();
  if (r.r_p > 0 && r.r_p <= in.host_radius) {
    const CoverageEstimate c = rogers_reed_coverage(r.r_p, in.host_radius, coverage);
    row.two_alpha = c.two_alpha;
    row.impacts_arc = c.impacts_arc;
    row.impacts_area = c.impacts_area;
  }
  ImpactsTable out;
  Table& t = out.table = impact_rows().table({row});
  t.meta["formulas"] = thesis ? "thesis" : "corrected";
  t.meta["guest"] = labels.guest;
  t.meta["host"] = labels.host;
  t.meta["yield_stress"] = format_g(in.yield_stress, 10) + " Pa (" + labels.yield_stress + ")";
  t.meta["load"] = labels.load;
  t.meta["coverage"] = format_g(coverage);
  t.meta["not_reproducible"] = join(r.not_reproducible);
  t.meta["notes"] = join(r.notes, " | ");
  if (thesis) {
    for (const auto& note : r.notes) out.warnings.push_back("thesis formulas: " + note);
  }
  if (!r.valid)
    out.warnings.push_back("H_p/R = " + format_g(r.H_p_over_R, 3) +
                           " >= 1: beyond small deformation, r_p^2 = 2 R H_p has no meaning "
                           "(docs/errata.md I28)");
  return out;
}

}  // namespace maic::impact_plugin
