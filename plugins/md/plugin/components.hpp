// The md library's components (plugin.cpp registers them).
#pragma once

#include "maic/plugin.hpp"

namespace maic::md_plugin {

Component collision_component();          // md.collision (plugin/collision.cpp)
Component critical_velocity_component();  // md.critical_velocity (plugin/critical_velocity.cpp)

}  // namespace maic::md_plugin
