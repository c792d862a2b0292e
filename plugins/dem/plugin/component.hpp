// dem.device as a Component: its parameters, outputs, checks and run (plugin.cpp registers it).
// dem_lammps builds its component from this one: the same parameters and tables, another
// integrator (DeviceRun's Stepper).
#pragma once

#include "maic/plugin.hpp"

namespace maic::dem_plugin {

Component device_component();

}  // namespace maic::dem_plugin
