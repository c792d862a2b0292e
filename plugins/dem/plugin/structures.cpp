// The structure parameters of dem.device declared field by field (maic/params.hpp: record,
// list, map): the core checks keys, required fields, dimensions and ranges from these, `maic
// plugins show` prints them, and the readers (species.cpp, pairs.cpp, particles.cpp, field.cpp)
// read them in SI through maic::Record. Each is a function-local static because a Record keeps
// a reference to its declaration.
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

Value vec3(double x, double y, double z) {
  return Value(Value::List{Value(x), Value(y), Value(z)});
}

// A species named like a particle of the workflow's particles: section is that particle: its
// radius and its material's density come from there (or must agree). Not the moduli: a DEM's
// are often softened on purpose (stiffness_scale, K1).
ParamSpec make_species() {
  // the defaults are the engine's (engine/params.hpp, dem::Material)
  return Param::list(
             "species",
             Param::fields({
                 Param::string("name",
                               "A word without '-': pair names are '<a>-<b>', in list "
                               "order; walls are 'wall'")
                     .unique_in_list(),
                 Param::integer("count",
                                "Particles inserted at random (times the box_scale "
                                "volume ratio, rounded)")
                     .range(0, 1e7),
                 Param::real("radius", dim::length, "Sphere radius").positive(),
                 Param::real("density", dim::density, "Material density").positive(),
                 Param::real("youngs_modulus", kind::modulus,
                             "Young's modulus E of the elastic models")
                     .positive()
                     .required_when("contact_model", contact_model_words(false)),
                 Param::real("poisson_ratio", dim::none, "Poisson ratio nu (Hertz-Mindlin)")
                     .above(-1)
                     .below(0.5)
                     .def(0.3),
                 Param::real("restitution", dim::none, "Normal coefficient of restitution e")
                     .above(0)
                     .at_most(1)
                     .def(0.8),
                 Param::real("friction", dim::none, "Coulomb sliding friction mu")
                     .non_negative()
                     .def(0.5),
                 Param::real(
                     "stiffness", kind::stiffness,
                     "Loading stiffness K1 of the spring models (Walton-Braun, thesis eq 4.5)")
                     .positive()
                     .required_when("contact_model", contact_model_words(true)),
                 Param::real("dipole_moment", dim::magnetic_moment,
                             "Point-dipole moment (A m^2, or emu); 0: not magnetic")
                     .non_negative()
                     .def(0.0),
             }),
             "The particle species, one record each")
      .at_least_items(1)
      .binds_items("name", {{"radius", "radius", dim::length},
                            {"density", "material.density", dim::density}});
}

ParamSpec make_pairs() {
  return Param::map("pairs",
                    Param::fields({
                        Param::real("restitution", dim::none, "Restitution of the pair")
                            .above(0)
                            .at_most(1)
                            .optional(),
                        Param::real("friction", dim::none, "Friction of the pair")
                            .non_negative()
                            .optional(),
                        Param::real("stiffness", kind::stiffness,
                                    "Walton-Braun K1 of the pair (walton_braun only)")
                            .positive()
                            .optional(),
                    }),
                    "Contact values of particular pairs, replacing the mixing rules (e, mu: "
                    "arithmetic means; K1: harmonic mean), e.g. {magnet-host: {restitution: 0.6, "
                    "friction: 0.3, stiffness: 500 N/m}, host-wall: {restitution: 0.5}}; pair "
                    "names '<a>-<b>' in either order, walls '<a>-wall'")
      .def(Value(Value::Map{}));
}

ParamSpec make_particles() {
  return Param::list(
             "particles",
             Param::fields({
                 Param::string("species", "A name of the species list"),
                 Param::vector3("position", dim::length, "Centre, inside the box"),
                 Param::vector3("velocity", dim::velocity, "Initial velocity").def(vec3(0, 0, 0)),
                 Param::vector3("angular_velocity", kind::angular_velocity,
                                "Initial angular velocity")
                     .def(vec3(0, 0, 0)),
                 Param::vector3("dipole_direction", dim::none,
                                "Direction of a magnet's moment (normalised; not zero)")
                     .def(vec3(0, 0, 1)),
             }),
             "Explicitly placed particles; inside the box, not overlapping; the species counts "
             "are inserted at random around them")
      .def(Value(Value::List{}));
}

ParamSpec make_loops() {
  return Param::list(
             "loops",
             Param::fields({
                 Param::vector3("centre", dim::length, "The loop's centre; null: the box centre")
                     .def(Value()),
                 Param::vector3("axis", dim::none, "The loop's axis (normalised; not zero)")
                     .def(vec3(0, 0, 1)),
                 Param::real("radius", dim::length, "Winding radius").positive(),
                 Param::real("turns", dim::none, "Turns: the loop carries I0 x turns")
                     .positive()
                     .def(1.0),
                 Param::real("phase", kind::angle, "Phase of the loop's current").def(0.0),
             }),
             "field_mode loops: circular current loops; loop k carries I0 turns sin(2 pi f t + "
             "phase + phase_k): two sets a quarter period apart make a rotating field")
      .def(Value());
}

}  // namespace

const ParamSpec& species_param() {
  static const ParamSpec s = make_species();
  return s;
}

const ParamSpec& pairs_param() {
  static const ParamSpec s = make_pairs();
  return s;
}

const ParamSpec& counts_param() {
  static const ParamSpec s =
      Param::map("counts", Param::integer("count", "Particles of the species").range(0, 1e7),
                 "Counts that override the species list's, {name: count}, e.g. {magnet: 20}. To "
                 "sweep one species' count, sweep species.<name>.count instead: a number column "
                 "rather than this mapping's text")
          .def(Value(Value::Map{}));
  return s;
}

const ParamSpec& box_param() {
  static const ParamSpec s =
      Param::record("box",
                    {Param::real("x", dim::length, "Length along x").positive(),
                     Param::real("y", dim::length, "Length along y").positive(),
                     Param::real("z", dim::length, "Height (gravity along -z)").positive()},
                    "Box lengths; the box spans [0, x] x [0, y] x [0, z]")
          .def(Value(
              Value::Map{{"x", Value("2.5 cm")}, {"y", Value("2.5 cm")}, {"z", Value("6 cm")}}));
  return s;
}

const ParamSpec& particles_param() {
  static const ParamSpec s = make_particles();
  return s;
}

const ParamSpec& loops_param() {
  static const ParamSpec s = make_loops();
  return s;
}

const ParamSpec& speed_times_param() {
  static const ParamSpec s =
      Param::list("speed_times", Param::real("time", dim::time, "A time after the switch-on"),
                  "Times of the speed histograms (speed_distributions, thesis Figs 4.22-4.26) "
                  "after the switch-on, in [-settle, duration]; []: the end of the run")
          .def(Value(Value::List{}));
  return s;
}

}  // namespace maic::dem_plugin
