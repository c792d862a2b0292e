// The device the engine tests of dem_lammps share: one Hertz–Mindlin species (its walls of the
// same material) in a 2 cm box without gravity, the box split at z = 0.01 m on two ranks.
#pragma once

#include "engine/contact_models.hpp"
#include "engine/params.hpp"

namespace dem_lammps_test {

inline maic::dem::Params one_species(const maic::dem::Species& s, double dt) {
  maic::dem::Params p;
  p.species = {s};
  p.wall = s.material;
  p.model = maic::dem::NormalModel::HertzMindlin;
  p.gravity = Eigen::Vector3d::Zero();
  p.box_lo = Eigen::Vector3d::Zero();
  p.box_hi = Eigen::Vector3d::Constant(0.02);
  p.dt = dt;
  p.skin = 2e-4;
  return p;
}

}  // namespace dem_lammps_test
