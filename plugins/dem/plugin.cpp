// The dem library: the MAIC device as a discrete element model (thesis sec. 4.3, 4.4). This layer
// runs the engine: parameters -> engine inputs (plugin/parse.hpp: species.cpp, device_params.cpp),
// the time loop with progress, engine results -> tables (plugin/tables.cpp). Every formula
// (contacts, dipoles, fields, integration, diagnostics) is in engine/.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/system.hpp"
#include "maic/plugin.hpp"
#include "maic/schemas/collisions.hpp"
#include "plugin/parse.hpp"
#include "plugin/tables.hpp"

namespace {

using namespace maic;
using namespace maic::dem_plugin;

void run_device(RunContext& ctx) {
  std::vector<int> counts;
  dem::Params e = engine_params(ctx.params(), ctx.threads(), counts);
  std::unique_ptr<dem::System> sys;
  try {
    sys = std::make_unique<dem::System>(e);
  } catch (const std::invalid_argument& err) {
    throw Error(std::string("time_step: ") + err.what());
  }
  try {
    sys->insert_random(counts, ctx.seed());
  } catch (const std::runtime_error& err) {
    throw Error(std::string("insertion: ") + err.what());
  }
  const double duration = ctx.real("duration");
  const long nsteps = std::max(1L, std::lround(std::ceil(duration / e.dt - 1e-9)));
  const double every = ctx.real("sample_every") > 0 ? ctx.real("sample_every") : duration / 10;
  const int interval = static_cast<int>(std::max(1L, std::lround(every / e.dt)));
  const int ncells = static_cast<int>(ctx.integer("density_cells"));
  sys->set_diagnostics(interval, ncells);
  const long chunk = std::max(1L, nsteps / 100);
  for (long done = 0; done < nsteps;) {
    if (ctx.cancelled()) throw Cancelled();
    const long n = std::min(chunk, nsteps - done);
    sys->run(n);
    done += n;
    ctx.progress(static_cast<double>(done) / nsteps, "t = " + fmt(sys->time()) + " s, " +
                                                         std::to_string(sys->collisions().size()) +
                                                         " collisions");
  }
  const double window = ctx.params().given("stats_window") && ctx.real("stats_window") > 0
                            ? ctx.real("stats_window")
                            : duration;
  const double t0 = std::max(0.0, sys->time() - window);
  ctx.set_output("collisions", collisions_table(*sys, t0, ctx.params()));
  ctx.set_output("collision_counts", collision_counts_table(*sys, t0, sys->time() + e.dt));
  ctx.set_output("number_density", number_density_table(*sys, ncells));
  ctx.set_output("mean_speeds", mean_speeds_table(*sys));
}

Component device() {
  Component c;
  c.name = "dem.device";
  c.version = "1";
  c.doc =
      "DEM of the MAIC device (thesis sec. 4.3, 4.4): spheres of several species inserted at "
      "random in a closed box, falling under gravity, magnets driven by the coil's field; "
      "collision log, collision counts, number density and mean speeds";
  c.params = device_param_specs();
  c.outputs = {
      Port::table("collisions", schemas::collisions(),
                  "One row per contact in the window, plus rebound_velocity, id_1, id_2, "
                  "reduced_mass, effective_radius; meta: contact_model, stiffness/E, time_step"),
      Port::table("collision_counts", counts_schema(), "Collisions per pair in the window"),
      Port::table("number_density", density_schema(), "Fraction of each species per cell"),
      Port::table("mean_speeds", speeds_schema(), "Mean translational and rotational speeds"),
  };
  c.validate = validate_device;
  c.run = run_device;
  return c;
}

Library make_library() {
  return Library{"dem", MAIC_VERSION_STRING, {device()}};
}

}  // namespace

MAIC_PLUGIN(make_library)
