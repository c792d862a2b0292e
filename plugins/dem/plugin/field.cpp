// dem.device's external field: the field parameters, their translation into the engine's
// FieldParams (engine/params.hpp; formulas in engine/magnetics.hpp), field_strength as an
// alternative to the current, and the `field` output table (the field's amplitude at the
// container's centre and on its vertical mid-plane).
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/magnetics.hpp"
#include "maic/errors.hpp"
#include "maic/record.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

Eigen::Vector3d unit_axis(const Value& v, const std::string& at) {
  const Eigen::Vector3d a = vector3_value(v, at, dim::none);
  if (!(a.norm() > 0.0)) throw InputError(v.where(), at + ": the axis must not be zero");
  return a.normalized();
}

// A vector parameter whose default (null) is the box centre.
Eigen::Vector3d point_or_centre(const Params& p, const char* name, const Eigen::Vector3d& box) {
  const Value& v = p.value(name);
  return v.is_null() ? Eigen::Vector3d(0.5 * box) : vector3_value(v, name, dim::length);
}

// The distance from x to loop l's wire, the circle of l.radius about l.centre in the plane
// normal to l.axis [m]; the field diverges as it goes to zero.
double wire_distance(const dem::CurrentLoop& l, const Eigen::Vector3d& x) {
  const Eigen::Vector3d r = x - l.centre;
  const double along = r.dot(l.axis);
  return std::hypot(along, (r - along * l.axis).norm() - l.radius);
}

// Whether loop l's wire passes through the open box (0, box): a particle could then sit on it,
// where force and torque are infinite. The circle is sampled every 0.1 degree, which misses at
// most a dip of radius * 4e-7 into the box, far below any particle's radius.
bool wire_in_box(const dem::CurrentLoop& l, const Eigen::Vector3d& box) {
  Eigen::Vector3d u = l.axis.unitOrthogonal(), v = l.axis.cross(u);
  for (int k = 0; k < 3600; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / 3600.0;
    const Eigen::Vector3d x = l.centre + l.radius * (std::cos(phi) * u + std::sin(phi) * v);
    if ((x.array() > 0.0).all() && (x.array() < box.array()).all()) return true;
  }
  return false;
}

std::vector<dem::CurrentLoop> parse_loops(const Value& tree, const Eigen::Vector3d& box) {
  std::vector<dem::CurrentLoop> loops;
  for (const Record& item : records(loops_param(), tree)) {
    dem::CurrentLoop l;
    l.centre = item.has("centre")
                   ? vector3_value(item.value("centre"), item.path() + ".centre", dim::length)
                   : Eigen::Vector3d(0.5 * box);
    l.axis = unit_axis(item.value("axis"), item.path() + ".axis");
    l.radius = item.real("radius");
    l.turns = item.real("turns");
    l.phase = item.real("phase");
    if (wire_in_box(l, box))
      throw InputError(item.where(), item.path() +
                                         ": the loop's wire passes through the container (box), "
                                         "where a particle would meet an infinite field; move "
                                         "the loop outside the box or around it");
    loops.push_back(l);
  }
  return loops;
}

// The words of field_mode, declared once for the parameter and for reading it.
const Choices<dem::FieldMode>& field_modes() {
  static const Choices<dem::FieldMode> c{
      {"off", dem::FieldMode::None},          {"solenoid", dem::FieldMode::Solenoid},
      {"rotating", dem::FieldMode::Rotating}, {"finite_solenoid", dem::FieldMode::FiniteSolenoid},
      {"loops", dem::FieldMode::Loops},       {"map", dem::FieldMode::Map}};
  return c;
}

}  // namespace

std::vector<ParamSpec> field_param_specs() {
  return Param::section(
      "external field",
      {
          Param::choice(
              "field_mode", field_modes(),
              "External field: none; an infinite solenoid B = mu0 N I0 sin(2 pi f t + phase) "
              "z (thesis eq 4.17); a uniform field of magnitude mu0 N I0 rotating in x-z; a "
              "finite solenoid (coil_radius, coil_length, coil_centre, coil_axis; Derby & "
              "Olbert 2010); circular current loops (loops; Biot-Savart, Smythe 1950); or a "
              "tabulated field (map: field_map, trilinear). The last three have gradients: "
              "their force grad(m.B) acts on the magnets")
              .def("off"),
          Param::real("turns_per_metre", dim::inverse_length,
                      "Coil turns per metre N (solenoid, rotating, finite_solenoid)")
              .non_negative()
              .def(0.0),
          Param::real("current", dim::current,
                      "Current amplitude I0 (every loop carries I0 x its turns); 0 with "
                      "field_strength: derived from it")
              .non_negative()
              .def(0.0),
          Param::real("frequency", kind::frequency, "Current frequency f").non_negative().def(0.0),
          Param::real("phase", kind::angle, "Phase (f = 0, phase = pi/2: a steady field)").def(0.0),
          Param::real("coil_radius", dim::length, "finite_solenoid: winding radius")
              .above(0)
              .def("5 cm"),
          Param::real("coil_length", dim::length, "finite_solenoid: length").above(0).def("10 cm"),
          Param::vector3(
              "coil_centre", dim::length,
              "finite_solenoid: the coil's centre in the box's coordinates (the box spans "
              "[0, box]); null: the box centre")
              .def(Value()),
          Param::vector3("coil_axis", dim::none, "finite_solenoid: the coil's axis (normalised)")
              .def(Value(Value::List{Value(0.0), Value(0.0), Value(1.0)})),
          loops_param(),
          Param::string(
              "field_map",
              "field_mode map: a CSV grid, relative to the workflow file: header x, y, z, "
              "Bx, By, Bz (optionally x[m] ... Bx[T] ...: SI only), one row per point of a "
              "regular grid (every combination of its x, y and z values, any order) that "
              "covers the box; B(x, t) = map(x) sin(2 pi f t + phase), scaled by "
              "field_strength if given")
              .def(""),
          Param::real(
              "field_strength", dim::magnetic_flux_density,
              "Alternative to the current: the field's amplitude (largest |B| over a period) "
              "at field_point, e.g. 35 mT; the current is scaled to give it. 0: use current")
              .non_negative()
              .def(0.0),
          Param::vector3(
              "field_point", dim::length,
              "Where field_strength holds, in the box's coordinates; null: the box centre")
              .def(Value()),
      });
}

dem::FieldParams field_params(const Params& p, const Eigen::Vector3d& box) {
  dem::FieldParams f;
  f.mode = p.choice("field_mode", field_modes());
  f.turns_per_m = p.real("turns_per_metre");
  f.current = p.real("current");
  f.frequency = p.real("frequency");
  f.phase = p.real("phase");
  f.radius = p.real("coil_radius");
  f.length = p.real("coil_length");
  f.centre = point_or_centre(p, "coil_centre", box);
  f.axis = unit_axis(p.value("coil_axis"), "coil_axis");
  f.loops = parse_loops(p.value("loops"), box);
  if (f.mode == dem::FieldMode::Loops && f.loops.empty())
    throw InputError(p.value("loops").where(),
                     "loops: field_mode loops needs at least one loop {centre, axis, radius}");
  if (f.mode == dem::FieldMode::Map) {
    if (p.given("current"))
      throw InputError(p.value("current").where(),
                       "current: with field_mode map the map gives the field; scale it with "
                       "field_strength");
    f.map = std::make_shared<const dem::FieldMap>(read_field_map(p));
    f.current = 1.0;  // the map's own values
  }
  const double strength = p.real("field_strength");
  if (strength > 0.0) {
    if (f.mode == dem::FieldMode::None)
      throw InputError(p.value("field_strength").where(),
                       "field_strength: field_mode is off; choose a field mode");
    if (p.given("current") && p.real("current") > 0.0)
      throw InputError(p.value("current").where(),
                       "current: give either current or field_strength, not both");
    const bool uses_turns = f.mode != dem::FieldMode::Loops && f.mode != dem::FieldMode::Map;
    if (uses_turns && !(f.turns_per_m > 0.0))
      throw InputError(p.value("turns_per_metre").where(),
                       "turns_per_metre: field_strength with field_mode " + p.string("field_mode") +
                           " needs turns_per_metre > 0 (the current is derived from it)");
    dem::FieldParams unit = f;
    unit.current = 1.0;
    const Eigen::Vector3d at = point_or_centre(p, "field_point", box);
    for (std::size_t k = 0; f.mode == dem::FieldMode::Loops && k < f.loops.size(); ++k)
      if (wire_distance(f.loops[k], at) < 1e-6 * f.loops[k].radius)
        throw InputError(p.value("field_point").where(),
                         "field_point: on the wire of loops[" + std::to_string(k) +
                             "], where the field is infinite; field_strength cannot be set there");
    const double per_amp = dem::ExternalField(unit).peak(at);
    if (!std::isfinite(per_amp))
      throw InputError(p.value("field_point").where(),
                       "field_point: the field is not finite there; field_strength cannot be set");
    if (!(per_amp > 0.0))
      throw InputError(p.value("field_point").where(),
                       "field_point: the field is zero there; field_strength cannot be set");
    f.current = strength / per_amp;
  }
  return f;
}

// The field's amplitude (peak |B| over a period) and its direction at the instant of the largest
// |B| at the box centre, at the centre and on the vertical x-z mid-plane (y = box/2) on an
// n x n grid spanning the box; with |grad B_peak| there (central differences, h = 1e-4 of the
// smallest box length), the gradient that pulls an aligned dipole (F = m grad|B|).
Table field_table(const dem::FieldParams& f0, const Eigen::Vector3d& box, int n) {
  dem::FieldParams f = f0;
  f.t_on = 0.0;
  const dem::ExternalField field(f);
  const Eigen::Vector3d centre = 0.5 * box;
  // the instant of the largest |B| at the centre, over one period in 720 steps
  double t_peak = 0.0;
  if (f.frequency > 0.0) {
    double best = -1.0;
    for (int k = 0; k < 720; ++k) {
      const double t = k / (720.0 * f.frequency);
      if (const double b = field.B(centre, t).norm(); b > best) best = b, t_peak = t;
    }
  }
  std::vector<double> x, y, z, peak, bx, by, bz, grad;
  std::vector<std::string> where;
  const double h = 1e-4 * box.minCoeff();
  auto add = [&](const Eigen::Vector3d& r, const char* label) {
    where.emplace_back(label);
    x.push_back(r.x());
    y.push_back(r.y());
    z.push_back(r.z());
    peak.push_back(field.peak(r));
    const Eigen::Vector3d b = field.B(r, t_peak);
    bx.push_back(b.x());
    by.push_back(b.y());
    bz.push_back(b.z());
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = h;
      g[k] = (field.peak(r + e) - field.peak(r - e)) / (2.0 * h);
    }
    grad.push_back(g.norm());
  };
  add(centre, "centre");
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      add(Eigen::Vector3d(box.x() * i / (n - 1), centre.y(), box.z() * k / (n - 1)), "slice");
  Table t;
  t.add("where", where)
      .add("x", "m", x)
      .add("y", "m", y)
      .add("z", "m", z)
      .add("B_peak", "T", peak)
      .add("Bx", "T", bx)
      .add("By", "T", by)
      .add("Bz", "T", bz)
      .add("grad_B_peak", "T/m", grad);
  t.meta["B_peak_at_centre"] = format_g(peak.front()) + " T";
  t.meta["current"] = format_g(f.current) + " A";
  t.meta["instant"] = format_g(t_peak) + " s after the switch-on (the largest |B| at the centre)";
  t.meta["columns"] =
      "where: centre, or slice (the vertical x-z mid-plane, y = box/2); B_peak: the largest |B| "
      "over a period; Bx, By, Bz: B at the instant; grad_B_peak: |grad B_peak|";
  return t;
}

}  // namespace maic::dem_plugin
