// The dem.device parameters -> engine inputs (engine/params.hpp). Every value arrives in SI from
// the core; structured parameters (species, box) are checked here, item by item, with errors at
// the offending value's file location.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact.hpp"
#include "engine/params.hpp"
#include "maic/format.hpp"
#include "maic/params.hpp"
#include "maic/table.hpp"
#include "maic/value.hpp"

namespace maic::dem_plugin {

// The structure parameters, declared field by field (structures.cpp): the core checks them
// before the component runs; the readers below take them in SI through maic::Record.
const ParamSpec& species_param();
const ParamSpec& pairs_param();
const ParamSpec& counts_param();
const ParamSpec& box_param();
const ParamSpec& particles_param();
const ParamSpec& loops_param();
const ParamSpec& speed_times_param();

struct SpeciesSpec {
  dem::Species species;
  int count = 0;
};

// The `species` list (species.cpp).
std::vector<SpeciesSpec> parse_species(const Value& tree);

// The `counts` mapping {species name: count} (species.cpp): overrides the counts of the species
// list, so that a sweep can vary one count without repeating the list.
void apply_counts(std::vector<SpeciesSpec>& species, const Value& counts);

// One explicitly placed particle and where it was given (for the placement errors).
struct Placed {
  dem::ParticleInit init;
  Location at;        // the list item's or the CSV row's location
  std::string label;  // "particles[3]", "particles_file row 4"
};

// The `particles` list (particles.cpp).
std::vector<Placed> parse_particles(const Value& tree, const std::vector<SpeciesSpec>& species);

// The `pairs` mapping (pairs.cpp): per-pair restitution, friction, and stiffness (K1) when the
// model takes_stiffness.
std::vector<dem::PairOverride> parse_pairs(const Value& tree,
                                           const std::vector<SpeciesSpec>& species,
                                           bool takes_stiffness);

// The `particles_file` CSV (particles_file.cpp): the same fields as the `particles` list, one
// particle a row; `file` is resolved against the workflow's directory.
std::vector<Placed> read_particles_csv(const std::string& file,
                                       const std::vector<SpeciesSpec>& species);

// The `particles_file` parameter resolved against the directory of the workflow that set it;
// empty when not given.
std::string particles_file_path(const Params& p);

// Explicit placement of the `particles` list followed by the `particles_file` rows, checked
// together: inside the box, no overlaps.
std::vector<dem::ParticleInit> placed_particles(const Params& p,
                                                const std::vector<SpeciesSpec>& species,
                                                const Eigen::Vector3d& box);

// `path` relative to the workflow's directory (absolute paths as they are).
std::filesystem::path resolve_path(const std::filesystem::path& workflow_dir,
                                   const std::string& path);

// The parameters that define a run, as text: a checkpoint may only restart the run it was
// written by (restart_from, checkpoint_every and trajectory_every may differ).
std::string checkpoint_key(const Params& p);

// The external field (field.cpp): its parameters, the engine's FieldParams for a box [m]
// (field_strength turned into a current), and the `field` output table (n x n slice points).
std::vector<ParamSpec> field_param_specs();
dem::FieldParams field_params(const Params& p, const Eigen::Vector3d& box);
Table field_table(const dem::FieldParams& f, const Eigen::Vector3d& box, int n);
// The field_map CSV (field_map_file.cpp): its path against the workflow's directory (empty when
// not given) and the grid it holds.
std::string field_map_path(const Params& p);
dem::FieldMap read_field_map(const Params& p);

// A 3-vector value [x, y, z] in SI of dimension d, or with units (particles.cpp); errors name
// `at` and the component.
Eigen::Vector3d vector3_value(const Value& v, const std::string& at, Dimension d);

// The `box` mapping {x, y, z} [m].
Eigen::Vector3d parse_box(const Value& tree);

// The box after box_scale / scale_mode [m], and the factor on the species counts.
Eigen::Vector3d device_box(const Params& p);
double volume_ratio(const Params& p);

// contact_model (contact_model.cpp): its words and doc from the engine's list of normal models,
// the chosen model, and whether its springs are a stiffness K1 [N/m] (Walton-Braun) rather than
// the materials' moduli; the words of the models that take a stiffness, and of those that don't.
std::vector<std::string> contact_model_words();
std::string contact_model_doc();
const dem::NormalModelInfo& contact_model(const Params& p);
bool takes_stiffness(const Params& p);
std::vector<std::string> contact_model_words(bool stiffness);

// Cross-parameter checks of dem.device, run by `maic validate`.
void validate_device(const Params& p);
// An engine refusal (std::invalid_argument from dem::System) as an InputError at the workflow
// parameter it is about (time_step, box, pairs or species).
[[noreturn]] void throw_engine_error(const Params& p, const std::invalid_argument& err);
// Warnings before the run: a time step close to the stability bound.
std::vector<std::string> advise_device(const Params& p, const std::map<std::string, Table>&);

// The engine's parameters; counts[s] receives the number of particles of species s to insert at
// random, placed the explicitly placed particles.
dem::Params engine_params(const Params& p, int threads, std::vector<int>& counts,
                          std::vector<dem::ParticleInit>& placed);

// `speed_times`: the times of the speed histograms [s after the field is switched on], sorted;
// an empty list gives the end of the run.
std::vector<double> parse_speed_times(const Params& p);

// The parameter declarations of dem.device.
std::vector<ParamSpec> device_param_specs();

}  // namespace maic::dem_plugin
