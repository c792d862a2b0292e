#include "plugin/component.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "maic/schemas/collisions.hpp"
#include "maic/schemas/granular_state.hpp"
#include "maic/schemas/meta.hpp"
#include "plugin/device_run.hpp"
#include "plugin/parse.hpp"
#include "plugin/tables.hpp"

namespace maic::dem_plugin {

namespace {

void run_device(RunContext& ctx) {
  DeviceRun run(ctx);
  run.run();
  run.set_outputs();
}

}  // namespace

Component device_component() {
  Component c;
  c.name = "dem.device";
  c.version = "4";  // 2: unbiased granular temperature (n - 1); 3: force-time durations, walls;
                    // 4: host_radius, window_duration in meta at full precision with units
                    // under stiffness_scale
  c.doc =
      "DEM of the MAIC device (thesis sec. 4.3, 4.4): spheres of several species inserted at "
      "random in a closed box, settling under gravity, then magnets driven by the coil's field; "
      "collision log, collision counts, number density, mean speeds, speed histograms, "
      "displacements and mixing index, and the field";
  c.params = device_param_specs();
  c.outputs = {
      Port::table("collisions", schemas::collisions(),
                  "One row per contact in the window, plus rebound_velocity, id_1, id_2, "
                  "reduced_mass, effective_radius; duration: the time of non-zero normal force "
                  "(a Walton-Braun contact ends at its residual overlap; a re-contact inside the "
                  "dent belongs to the same row); meta: contact_model, stiffness/E, time_step"),
      Port::table("collision_counts", counts_schema(), "Collisions per pair in the window"),
      Port::table("number_density", density_schema(), "Fraction of each species per cell"),
      Port::table("mean_speeds", speeds_schema(), "Mean translational and rotational speeds"),
      Port::table("granular_state", schemas::granular_state(),
                  "Per species and slab over the statistics window: number density, solid "
                  "fraction, granular temperature"),
      Port::table("speed_distributions", distributions_schema(),
                  "Histograms of |v| and |omega| per species at speed_times"),
      Port::any_table("displacement",
                      "Per species and diagnostic sample after the switch-on: the mean distance "
                      "from the position at the switch-on in particle diameters (thesis Fig 4.7)"),
      Port::any_table("mixing_index",
                      "Per diagnostic sample: Lacey's mixing index of the magnets among all "
                      "particles over mixing_cells^3 cells (0 segregated, ~1 random)"),
      Port::any_table("displacement_distribution",
                      "Per species at the end: the histogram of the displacement since the "
                      "switch-on in diameters (thesis Fig 4.8)"),
      Port::any_table("field",
                      "The external field at the box centre and on its vertical x-z mid-plane "
                      "(11 x 11 points): amplitude B_peak (largest |B| over a period), B at the "
                      "instant of the largest |B| at the centre, |grad B_peak|; meta "
                      "B_peak_at_centre, current"),
  };
  c.validate = validate_device;
  c.advise = advise_device;
  // a streamed log: the consumers' advise hooks warn before the run (schemas::meta::advise_rows)
  c.declare = [](const Params& p) {
    std::map<std::string, Table> out;
    if (p.boolean("collision_stream"))
      out["collisions"].meta[schemas::meta::kStreamedTo] = "<output>/<node>.collisions.h5";
    return out;
  };
  // the particles_file's and field_map's contents join the cache key: editing a file reruns the
  // node (and so do the checkpoint's, when the run restarts from one)
  c.cache_extra = [](const Params& p, const std::filesystem::path& dir) -> std::string {
    std::string out;
    for (const std::string& file : {particles_file_path(p), field_map_path(p),
                                    p.string("restart_from").empty()
                                        ? std::string()
                                        : resolve_path(dir, p.string("restart_from")).string()}) {
      if (file.empty()) continue;
      std::ifstream in(file, std::ios::binary);
      out.append(std::istreambuf_iterator<char>(in), {});
    }
    return out;
  };
  c.run = run_device;
  return c;
}

}  // namespace maic::dem_plugin
