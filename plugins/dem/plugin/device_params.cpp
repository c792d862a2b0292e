// dem.device: its parameter declarations, the box, wall, field and contact parameters, and their
// translation into engine parameters (engine/params.hpp). The species list is in species.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/system.hpp"
#include "maic/errors.hpp"
#include "maic/record.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

Eigen::Vector3d parse_box(const Value& tree) {
  const Record box(box_param(), tree, "box");
  return {box.real("x"), box.real("y"), box.real("z")};
}

namespace {

// box_scale on all three lengths, or on x and y at constant height
enum class ScaleMode { All, Horizontal };
const Choices<ScaleMode>& scale_modes() {
  static const Choices<ScaleMode> c{{"all", ScaleMode::All}, {"horizontal", ScaleMode::Horizontal}};
  return c;
}

}  // namespace

Eigen::Vector3d device_box(const Params& p) {
  Eigen::Vector3d L = parse_box(p.value("box"));
  const double s = p.real("box_scale");
  L.x() *= s;
  L.y() *= s;
  if (p.choice("scale_mode", scale_modes()) == ScaleMode::All) L.z() *= s;
  return L;
}

double volume_ratio(const Params& p) {
  const double s = p.real("box_scale");
  return p.choice("scale_mode", scale_modes()) == ScaleMode::All ? s * s * s : s * s;
}

namespace {

dem::Material wall_material(const Params& p) {
  dem::Material w;
  w.kn = p.real("wall_stiffness");
  w.youngs = p.real("wall_youngs_modulus");
  w.poisson = p.real("wall_poisson_ratio");
  w.restitution = p.real("wall_restitution");
  w.friction = p.real("wall_friction");
  return w;
}

}  // namespace

std::vector<double> parse_speed_times(const Params& p) {
  const Value& tree = p.value("speed_times");
  std::vector<double> out = reals(speed_times_param(), tree);
  const double lo = -p.real("settle"), hi = p.real("duration");
  for (std::size_t k = 0; k < out.size(); ++k)
    if (!(out[k] >= lo && out[k] <= hi))
      throw InputError(tree.as_list()[k].where(),
                       "speed_times[" + std::to_string(k) + "]: " + format_g(out[k]) +
                           " s is outside the run [-settle, duration] = [" + format_g(lo) + ", " +
                           format_g(hi) + "] s");
  if (out.empty()) out.push_back(hi);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The parameter an engine refusal is about: the engine speaks of its own Params (dt, box, pair
// overrides, species materials), the user of the workflow's parameters.
std::string engine_error_param(const std::string& what) {
  static const std::pair<const char*, const char*> kByText[] = {
      {"time step", "time_step"},  {"dt must", "time_step"},    {"empty box", "box"},
      {"override", "pairs"},       {"pair stiffness", "pairs"}, {"no species", "species"},
      {"species", "species"},      {"restitution", "species"},  {"friction", "species"},
      {"Walton–Braun", "species"}, {"dipole", "species"},       {"solenoid", "coil_radius"},
      {"coil axis", "coil_axis"},  {"loop", "loops"},           {"field map", "field_map"},
  };
  for (const auto& [text, param] : kByText)
    if (what.find(text) != std::string::npos) return param;
  return "species";
}

[[noreturn]] void throw_engine_error(const Params& p, const std::invalid_argument& err) {
  const std::string name = engine_error_param(err.what());
  throw InputError(p.value(name).where(), name + ": " + err.what());
}

void validate_device(const Params& p) {
  auto species = parse_species(p.value("species"));
  apply_counts(species, p.value("counts"));
  parse_pairs(p.value("pairs"), species, takes_stiffness(p));
  const auto given = placed_particles(p, species, device_box(p));
  long inserted = 0;
  for (const auto& s : species) inserted += std::lround(s.count * volume_ratio(p));
  if (inserted == 0 && given.empty())
    throw InputError(p.value("species").where(),
                     "species: the run has no particles (every count is 0 after counts and "
                     "box_scale, and neither particles nor particles_file places any); give a "
                     "species a count >= 1");
  parse_speed_times(p);
  if (p.given("stats_window") && p.real("stats_window") > p.real("duration"))
    throw InputError(p.value("stats_window").where(),
                     "stats_window: " + format_g(p.real("stats_window")) +
                         " s is longer than the duration " + format_g(p.real("duration")) + " s");
  const double box_z = device_box(p).z();
  if (p.real("insert_height") > box_z)
    throw InputError(p.value("insert_height").where(),
                     "insert_height: " + format_g(p.real("insert_height")) +
                         " m is above the box height " + format_g(box_z) + " m");
  if (p.real("time_step") > p.real("duration"))
    throw InputError(p.value("time_step").where(), "time_step: longer than the duration");
  // A restart would need the rows streamed before its checkpoint, which the checkpoint does not
  // hold (they left memory): not supported yet, and refused rather than losing rows.
  if (p.boolean("collision_stream"))
    for (const char* other : {"checkpoint_every", "restart_from"})
      if (std::string(other) == "restart_from" ? !p.string(other).empty() : p.real(other) > 0.0)
        throw InputError(p.value("collision_stream").where(),
                         std::string("collision_stream: true cannot be combined with ") + other +
                             " yet (a restarted run would lack the rows streamed before its "
                             "checkpoint); drop one of them");
  // What `run` refuses, validate refuses: the engine's checks on its parameters, the stability
  // bound of the time step among them (System's constructor).
  std::vector<int> counts;
  std::vector<dem::ParticleInit> placed;
  dem::Params e = engine_params(p, 1, counts, placed);
  try {
    dem::System probe(std::move(e));
  } catch (const std::invalid_argument& err) {
    throw_engine_error(p, err);
  }
}

dem::Params engine_params(const Params& p, int threads, std::vector<int>& counts,
                          std::vector<dem::ParticleInit>& placed) {
  dem::Params e;
  auto species = parse_species(p.value("species"));
  apply_counts(species, p.value("counts"));
  for (const auto& s : species) {
    e.species.push_back(s.species);
    counts.push_back(static_cast<int>(std::lround(s.count * volume_ratio(p))));
  }
  e.box_lo = Eigen::Vector3d::Zero();
  e.box_hi = device_box(p);
  placed = placed_particles(p, species, e.box_hi);
  e.pair_overrides = parse_pairs(p.value("pairs"), species, takes_stiffness(p));
  e.wall = wall_material(p);  // before the scale below, which covers the walls too
  // stiffness_scale: every modulus and spring of the run, for stiffness studies (issue 8)
  const double k = p.real("stiffness_scale");
  for (dem::Species& s : e.species) {
    s.material.youngs *= k;
    s.material.kn *= k;
  }
  e.wall.youngs *= k;
  e.wall.kn *= k;
  for (dem::PairOverride& o : e.pair_overrides) o.kn *= k;  // NaN stays NaN
  e.gravity = Eigen::Vector3d(0.0, 0.0, -p.real("gravity"));
  e.model = contact_model(p).model;
  e.field = field_params(p, e.box_hi);
  e.dipole_cutoff = p.real("dipole_cutoff") > 0.0 ? p.real("dipole_cutoff")
                                                  : std::numeric_limits<double>::infinity();
  e.hamaker = p.real("hamaker");
  e.vdw_cutoff = p.real("vdw_cutoff");
  e.dt = p.real("time_step");
  if (e.dt == 0.0) {  // automatic: t_c / 25 of the stiffest pair (the engine refuses > t_c / 20)
    try {
      e.dt = dem::System::max_time_step(e) * e.dt_safety / 25.0;
    } catch (const std::invalid_argument& err) {
      throw_engine_error(p, err);
    }
  }
  e.threads = threads;
  e.collision_log = true;
  // A non-magnetic sphere's orientation does not enter the dynamics (engine/params.hpp,
  // rotate_all): only the trajectory frames show it, so it is integrated only when they are
  // written (issue 18 part 2: a tenth of a mixture step). Magnets always turn.
  e.rotate_all = p.real("trajectory_every") > 0.0;
  return e;
}

std::vector<std::string> advise_device(const Params& p, const std::map<std::string, Table>&) {
  std::vector<std::string> out;
  if (p.real("time_step") == 0.0) return out;  // automatic: collision time / 25
  std::vector<int> counts;
  std::vector<dem::ParticleInit> placed;
  dem::Params e = engine_params(p, 1, counts, placed);
  const double bound = dem::System::max_time_step(e);
  const double ratio = e.dt / bound;
  // above 1 validate_device has refused the run
  if (ratio > 0.8)
    out.push_back("time_step " + format_g(e.dt) + " s is " + format_g(100 * ratio) +
                  " % of the stability bound " + format_g(bound) +
                  " s (collision time / 20 of the stiffest pair): contacts are resolved by ~" +
                  format_g(20 / ratio) + " steps; 0 picks collision time / 25");
  return out;
}

std::filesystem::path resolve_path(const std::filesystem::path& workflow_dir,
                                   const std::string& path) {
  const std::filesystem::path f(path);
  return f.is_absolute() ? f : (workflow_dir / f).lexically_normal();
}

std::string checkpoint_key(const Params& p) {
  Params q = p;
  q.set("restart_from", Value(""), false);
  q.set("checkpoint_every", Value(0.0), false);
  q.set("trajectory_every", Value(0.0), false);
  return q.canonical();
}

namespace {

std::vector<ParamSpec> particle_specs() {
  return Param::section(
      "particles and box",
      {
          box_param(),
          species_param(),
          counts_param(),
          Param::real(
              "box_scale", dim::none,
              "Scale-up of the box (thesis sec. 4.3.3): its lengths times box_scale (x, y "
              "and z, or x and y only, see scale_mode), the species counts times the volume "
              "ratio (constant particles per volume; rounded); insert_height is kept")
              .range(0.1, 100)
              .def(1.0),
          Param::choice("scale_mode", scale_modes(),
                        "box_scale acts on all three lengths, or on x and y at constant height")
              .def("all"),
          particles_param(),
          Param::string(
              "particles_file",
              "CSV of explicitly placed particles, relative to the workflow file: a header "
              "row species,x,y,z[,vx,vy,vz][,wx,wy,wz][,dx,dy,dz], then a particle a row in "
              "SI (m, m/s, rad/s); added to the particles list. Empty: none")
              .def(""),
          Param::real("insert_height", dim::length,
                      "Random insertion fills the bottom insert_height of the box (0: the whole "
                      "box); a lower fill settles sooner")
              .non_negative()
              .def(0.0),
      });
}

std::vector<ParamSpec> contact_specs() {
  return Param::section(
      "contact and forces",
      {
          Param::choice("contact_model", contact_model_words(), contact_model_doc())
              .def("walton_braun"),
          pairs_param(),
          Param::real("wall_stiffness", kind::stiffness, "Wall K1 (Walton-Braun)")
              .positive()
              .def("1000 N/m"),
          Param::real("wall_youngs_modulus", kind::modulus, "Wall E (Hertz-Mindlin)")
              .positive()
              .def("3.3 GPa"),
          Param::real("wall_poisson_ratio", dim::none, "Wall Poisson ratio")
              .range(-0.99, 0.49)
              .def(0.3),
          Param::real("wall_restitution", dim::none, "Wall restitution")
              .above(0)
              .at_most(1)
              .def(0.8),
          Param::real("wall_friction", dim::none, "Wall friction coefficient")
              .non_negative()
              .def(0.5),
          Param::real("stiffness_scale", dim::none,
                      "Factor on every Young's modulus (Hertz-Mindlin) or spring K1 (Walton-Braun) "
                      "of the species, walls and pairs: a softer DEM for longer time steps, or a "
                      "stiffness study (workflows/stiffness_study.yaml). Forces that feed the "
                      "adhesion models can be rebuilt independent of it (force_from: hertz_impact)")
              .range(1e-6, 1e6)
              .def(1.0),
          Param::real("gravity", dim::acceleration, "Gravity, along -z")
              .non_negative()
              .def("9.81 m/s^2"),
          Param::real("dipole_cutoff", dim::length,
                      "Dipole-dipole forces between magnets closer than this (centre distance); 0: "
                      "all pairs. The pair force falls as r^-4: at 4 diameters it is 0.4 % of the "
                      "contact value")
              .non_negative()
              .def(0.0),
          Param::real("hamaker", dim::energy, "Hamaker constant of the vdW force (0: off)")
              .non_negative()
              .def(0.0),
          Param::real("vdw_cutoff", dim::length, "vdW acts for surface gaps below this")
              .non_negative()
              .def(0.0),
      });
}

std::vector<ParamSpec> time_specs() {
  return Param::section(
      "time",
      {
          Param::real("settle", dim::time,
                      "Settling time under gravity with the field off, before it is switched on "
                      "(thesis sec. 4.4.1: statistics 'after the particles are deposited'); every "
                      "output time counts from the switch-on (settling samples are negative). The "
                      "default covers the 0.11 s fall through the thesis's 6 cm box and its first "
                      "rebounds")
              .non_negative()
              .def("0.2 s"),
          Param::real("duration", dim::time, "Simulated time after the field is switched on")
              .positive(),
          Param::real("time_step", dim::time,
                      "Time step; must be below the engine's limit (collision time / 20 of the "
                      "stiffest pair; Hertz-Mindlin at 1 m/s). 0: automatic, collision time / 25")
              .non_negative()
              .def("1e-6 s"),
          Param::real("checkpoint_every", dim::time,
                      "Interval of the checkpoints of a long run, <output>/<node>.checkpoint (each "
                      "replaces the last, written atomically); 0: none")
              .non_negative()
              .def(0.0),
          Param::string("restart_from",
                        "Checkpoint to resume the same run from (relative to the workflow file): "
                        "the tables equal those of the uninterrupted run. Empty: start afresh")
              .def(""),
      });
}

std::vector<ParamSpec> output_specs() {
  return Param::section(
      "outputs",
      {
          Param::real("stats_window", dim::time,
                      "Collisions (table and counts) starting in the last stats_window of the "
                      "duration, [duration - window, duration] after the switch-on; 0: the whole "
                      "duration (settling collisions are never counted)")
              .non_negative()
              .def(0.0),
          Param::real(
              "trajectory_every", dim::time,
              "Interval of the trajectory frames (positions, velocities, angular velocities, "
              "orientations) written to <output>/<node>.trajectory.h5 with an .xdmf for "
              "ParaView, from the insertion on; 0: none")
              .non_negative()
              .def(0.0),
          Param::boolean("collision_stream",
                         "Write the collisions (the rows of the collisions table) to "
                         "<output>/<node>.collisions.h5 as the run goes instead of holding them "
                         "until it ends: for beds whose log outgrows memory. The collisions "
                         "table then has no rows (its meta says where they are); "
                         "collision_counts stays complete. Components that read the rows "
                         "(impact, coating) refuse such a table")
              .def(false),
          Param::real("sample_every", dim::time, "Diagnostics interval (0: duration / 10)")
              .non_negative()
              .def(0.0),
          Param::integer("mixing_cells",
                         "Cells along each axis of the box for Lacey's mixing index (mixing_index)")
              .range(1, 100)
              .def(4),
          Param::integer("displacement_bins",
                         "Bins of the displacement histogram (displacement_distribution)")
              .range(1, 100000)
              .def(20),
          Param::integer("density_cells", "Horizontal cells of the number density")
              .range(1, 1000)
              .def(5),
          Param::integer("granular_cells",
                         "Horizontal slabs of the granular_state table (density, solid fraction, "
                         "granular temperature over the statistics window)")
              .range(1, 10000)
              .def(20),
          speed_times_param(),
          Param::integer("speed_bins", "Bins of each speed histogram").range(1, 100000).def(20),
          Param::real(
              "speed_max", dim::velocity,
              "Upper edge of the translational histogram; speeds above it join the last bin "
              "(upper edge inf). 0: the species' largest speed over the histogram times")
              .non_negative()
              .def(0.0),
          Param::real("spin_max", kind::angular_velocity,
                      "Upper edge of the rotational histogram, as speed_max")
              .non_negative()
              .def(0.0),
      });
}

}  // namespace

std::vector<ParamSpec> device_param_specs() {
  std::vector<ParamSpec> specs;
  for (auto group :
       {particle_specs(), contact_specs(), time_specs(), output_specs(), field_param_specs()})
    for (ParamSpec& s : group) specs.push_back(std::move(s));
  return specs;
}

}  // namespace maic::dem_plugin
