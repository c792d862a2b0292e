// The dem_lammps library: dem.device's device run on LAMMPS's library (issue 19;
// docs/dem_lammps.md). The component takes dem.device's parameters and writes its tables
// (maic_dem_layer); what LAMMPS lacks, or this backend does not translate yet, is refused by
// validate and run alike. The translation and every formula are in engine/.
#include <mutex>
#include <stdexcept>

#include "engine/device.hpp"
#include "maic/plugin.hpp"
#include "plugin/component.hpp"
#include "plugin/device_run.hpp"
#include "plugin/lammps_stepper.hpp"
#include "plugin/parse.hpp"

namespace {

using namespace maic;

// The parameters whose values this backend cannot honour, and why.
void refuse_unsupported(const Params& p) {
  if (p.string("contact_model") != "hertz_mindlin")
    throw InputError(p.value("contact_model").where(),
                     "contact_model: " + p.string("contact_model") +
                         " is not in LAMMPS (its pair granular has no Walton-Braun law); "
                         "dem_lammps.device runs hertz_mindlin only; use dem.device");
  if (p.real("hamaker") > 0.0)
    throw InputError(p.value("hamaker").where(),
                     "hamaker: van der Waals is not in LAMMPS's pair granular in dem.device's "
                     "form; 0 only with dem_lammps.device");
  for (const char* name : {"trajectory_every", "checkpoint_every"})
    if (p.real(name) > 0.0)
      throw InputError(p.value(name).where(), std::string(name) +
                                                  ": not available with dem_lammps.device "
                                                  "(0 only)");
  if (!p.string("restart_from").empty())
    throw InputError(p.value("restart_from").where(),
                     "restart_from: dem_lammps.device cannot restart a run");
}

// Whatever else the engine refuses, as it would at run time.
void refuse_unsupported_engine(const Params& p) {
  std::vector<int> counts;
  std::vector<dem::ParticleInit> placed;
  const dem::Params e = dem_plugin::engine_params(p, 1, counts, placed);
  try {
    dem_lammps::check_supported(e);
  } catch (const std::invalid_argument& err) {
    throw InputError(p.value("species").where(), err.what());
  }
}

// Ours first: a Walton-Braun workflow hears that LAMMPS lacks the model before it hears what
// dem.device would want of it.
void validate(const Params& p) {
  refuse_unsupported(p);
  dem_plugin::validate_device(p);
  refuse_unsupported_engine(p);
}

void run(RunContext& ctx) {
  refuse_unsupported(ctx.params());
  refuse_unsupported_engine(ctx.params());
  // one LAMMPS run at a time in a process (MPI is serialised, LAMMPS's exit handler has one
  // active log)
  static std::mutex one_at_a_time;
  std::lock_guard lock(one_at_a_time);
  dem_lammps_plugin::LammpsStepper stepper(dem_lammps_plugin::lammps_comm(ctx.mpi_communicator()));
  dem_plugin::DeviceRun r(ctx, &stepper);
  r.run();
  r.set_outputs();
}

Component device() {
  Component c = dem_plugin::device_component();
  // new strings moved in, not literals assigned over dem.device's (GCC 12 warns falsely of an
  // overlapping copy there, its bug 105329)
  c.name = std::string("dem_lammps.device");
  c.version = std::string("1");
  c.doc = std::string(
      "dem.device's device (the same parameters and tables) stepped by LAMMPS's library (pair "
      "granular Hertz-Mindlin, fix wall/gran, the collision log read at every step; "
      "docs/dem_lammps.md); magnets and the coil field by dem.device's formulas in a fix "
      "external callback. Not in LAMMPS, refused: contact_model walton_braun, hamaker > 0. "
      "Not yet: trajectory_every, checkpoint_every, restart_from. Under mpirun: on the node's "
      "ranks (LAMMPS's domain decomposition)");
  c.validate = validate;
  c.mpi_parallel = true;
  c.run = run;
  return c;
}

Library make_library() {
  return Library{
      "dem_lammps", MAIC_VERSION_STRING, {device()}, {{"materials", "materials/materials.yaml"}}};
}

}  // namespace

MAIC_PLUGIN(make_library)
