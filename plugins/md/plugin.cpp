// The md library: Lennard-Jones collisions of two FCC nanoparticles (thesis chapter 2). This layer
// turns parameters into engine inputs and engine results into tables; the physics is in engine/
// (units.hpp: the SI conversion, collision.hpp: placement, observables, the outcome criterion and
// the critical-velocity bisection). The shared parameters are in plugin/params.cpp, the
// components in plugin/collision.cpp and plugin/critical_velocity.cpp, the table building in
// plugin/tables.cpp.
#include "maic/plugin.hpp"
#include "plugin/components.hpp"

namespace {

maic::Library make_library() {
  return maic::Library{
      "md",
      "0.1.0",
      {maic::md_plugin::collision_component(), maic::md_plugin::critical_velocity_component()}};
}

}  // namespace

MAIC_PLUGIN(make_library)
