#include "plugin/impacts.hpp"

#include <cmath>
#include <limits>

#include "plugin/text.hpp"

namespace maic::impact_plugin {

using namespace maic::impact;

Schema impacts_schema() {
  return Schema{
      "impacts",
      {
          {"velocity", ColumnType::Float64, "m/s", "normal impact velocity v"},
          {"psi", ColumnType::Float64, "m/s", "limiting elastic velocity (eq 3.1 corrected)"},
          {"h_e", ColumnType::Float64, "m", "approach of the centres at first yield (eq 3.3)"},
          {"Q_e", ColumnType::Float64, "J", "elastic energy in the annulus, m psi^2/2"},
          {"Q_p", ColumnType::Float64, "J", "energy dissipated in plastic deformation"},
          {"Q_pe", ColumnType::Float64, "J", "elastic energy stored in the plastic zone"},
          {"r_p", ColumnType::Float64, "m", "projected radius of the plastic zone"},
          {"H_p", ColumnType::Float64, "m", "depth of permanent deformation"},
          {"P1", ColumnType::Float64, "N", "JKR apparent Hertz load (eq 3.9 with its '+')"},
          {"U_M", ColumnType::Float64, "J", "JKR load energy P0 delta (eq 3.7)"},
          {"U_S", ColumnType::Float64, "J", "JKR surface energy w pi a^2 (eq 3.8)"},
          {"U_T", ColumnType::Float64, "J", "the thesis's total adhesive energy U_M + U_S"},
          {"k1", ColumnType::Float64, "m^2/N", "guest (1 - nu^2)/(pi E)"},
          {"k2", ColumnType::Float64, "m^2/N", "host (1 - nu^2)/(pi E)"},
          {"K", ColumnType::Float64, "Pa", "4/(3 pi (k1 + k2)), used in both modes"},
          {"k1_printed", ColumnType::Float64, "m^2/N",
           "guest (1 - nu)/(pi E) as printed (reported only)"},
          {"k2_printed", ColumnType::Float64, "m^2/N",
           "host (1 - nu)/(pi E) as printed (reported only)"},
          {"K_printed", ColumnType::Float64, "Pa", "K from the printed k (reported only)"},
          {"R_C", ColumnType::Float64, "m", "effective radius R1 R2/(R1 + R2)"},
          {"m", ColumnType::Float64, "kg", "guest mass in the energy balance (thesis: 3 digits)"},
          {"P0", ColumnType::Float64, "N", "external load"},
          {"work_of_adhesion", ColumnType::Float64, "J/m^2", "Dupre w (the thesis's Delta gamma)"},
          {"elastic", ColumnType::Int64, "1", "1 when v < psi"},
          {"valid", ColumnType::Int64, "1", "1 when H_p < guest radius (small deformation)"},
          {"H_p_over_R", ColumnType::Float64, "1", "H_p / guest radius"},
          {"two_alpha", ColumnType::Float64, "1",
           "angle subtended by the plastic zone at the host centre [rad]"},
          {"coverage_impacts_arc", ColumnType::Float64, "1",
           "impacts for the coverage, thesis arc count (inf when r_p = 0)"},
          {"coverage_impacts_area", ColumnType::Float64, "1",
           "impacts for the coverage, area count (inf when r_p = 0)"},
      },
      "one Rogers-Reed impact of a guest on a host, with the JKR energies of the adhered guest"};
}

ImpactsTable impacts_table(const RogersReedInput& in, double coverage, const ImpactLabels& labels) {
  const RogersReedResult r = rogers_reed(in);
  const bool thesis = in.formulas == RogersReedInput::Formulas::thesis;
  double two_alpha = 0, arc = std::numeric_limits<double>::infinity(), area = arc;
  if (r.r_p > 0 && r.r_p <= in.host_radius) {
    const CoverageEstimate c = rogers_reed_coverage(r.r_p, in.host_radius, coverage);
    two_alpha = c.two_alpha;
    arc = c.impacts_arc;
    area = c.impacts_area;
  }
  ImpactsTable out;
  Table& t = out.table;
  auto col = [&t](const char* name, const char* unit, double x) {
    t.add(name, unit, std::vector<double>{x});
  };
  col("velocity", "m/s", in.velocity);
  col("psi", "m/s", r.psi);
  col("h_e", "m", r.h_e);
  col("Q_e", "J", r.Q_e);
  col("Q_p", "J", r.Q_p);
  col("Q_pe", "J", r.Q_pe);
  col("r_p", "m", r.r_p);
  col("H_p", "m", r.H_p);
  col("P1", "N", r.P1);
  col("U_M", "J", r.U_M);
  col("U_S", "J", r.U_S);
  col("U_T", "J", r.U_T);
  col("k1", "m^2/N", r.k1);
  col("k2", "m^2/N", r.k2);
  col("K", "Pa", r.K);
  col("k1_printed", "m^2/N", r.k1_printed);
  col("k2_printed", "m^2/N", r.k2_printed);
  col("K_printed", "Pa", r.K_printed);
  col("R_C", "m", r.R_C);
  col("m", "kg", r.m);
  col("P0", "N", r.P0);
  col("work_of_adhesion", "J/m^2", in.work_of_adhesion);
  t.add("elastic", "1", std::vector<std::int64_t>{r.elastic});
  t.add("valid", "1", std::vector<std::int64_t>{r.valid});
  col("H_p_over_R", "1", r.H_p_over_R);
  col("two_alpha", "1", two_alpha);
  col("coverage_impacts_arc", "1", arc);
  col("coverage_impacts_area", "1", area);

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
