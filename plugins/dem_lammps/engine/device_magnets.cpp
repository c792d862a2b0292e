// Device::apply_magnets: the magnets' forces and torques of a step, from dem.device's formulas
// (magnetics.hpp: point dipoles, Jackson eqs 5.56, 5.69-5.72; the coil's field and its
// gradient force), added inside fix external's callback: the forces through the fix's own
// array, the torques into LAMMPS's torque array before the final velocity update.
//
// Every rank needs every magnet's position and moment (a magnet feels all others, within
// Params::dipole_cutoff): the ranks share their magnets at each step (50 magnets: 350 doubles).
// The sum over partners runs in particle order on every rank, so the result does not depend on
// where LAMMPS put the magnets.
#include <lammps/library.h>

#include <algorithm>

#include "engine/all_gather.hpp"
#include "engine/device.hpp"

namespace maic::dem_lammps {

namespace {

struct Magnet {
  int id;
  Eigen::Vector3d x, m;
};

constexpr int kMagnetDoubles = 7;  // id, x (3), m (3)

}  // namespace

void Device::apply_magnets(long step, int nlocal, double** f) {
  if (!magnets_) return;
  void* h = session_->handle();
  const int* tag = static_cast<const int*>(lammps_extract_atom(h, "id"));
  auto** x = static_cast<double**>(lammps_extract_atom(h, "x"));
  auto** mu = static_cast<double**>(lammps_extract_atom(h, "mu"));
  auto** torque = static_cast<double**>(lammps_extract_atom(h, "torque"));
  std::vector<double> mine;
  for (int i = 0; i < nlocal; ++i)
    if (mu[i][3] > 0.0)
      mine.insert(mine.end(),
                  {double(tag[i] - 1), x[i][0], x[i][1], x[i][2], mu[i][0], mu[i][1], mu[i][2]});
  const std::vector<double> all = all_gather(comm_, mine);
  std::vector<Magnet> magnets;
  for (std::size_t q = 0; q < all.size(); q += kMagnetDoubles)
    magnets.push_back(
        {int(all[q]), {all[q + 1], all[q + 2], all[q + 3]}, {all[q + 4], all[q + 5], all[q + 6]}});
  std::sort(magnets.begin(), magnets.end(),
            [](const Magnet& a, const Magnet& b) { return a.id < b.id; });
  const dem::Params& p = params();
  const double t = static_cast<double>(step) * p.dt;
  const double cut2 = p.dipole_cutoff * p.dipole_cutoff;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mu[i][3] > 0.0)) continue;
    const Eigen::Vector3d xi(x[i][0], x[i][1], x[i][2]), mi(mu[i][0], mu[i][1], mu[i][2]);
    Eigen::Vector3d fi = Eigen::Vector3d::Zero(), ti = Eigen::Vector3d::Zero();
    if (p.dipole_dipole)
      for (const Magnet& b : magnets) {
        if (b.id == tag[i] - 1) continue;
        const Eigen::Vector3d r = xi - b.x;  // from the partner to i
        if (r.squaredNorm() >= cut2) continue;
        fi += dem::dipole_force(mi, b.m, r);
        ti += dem::dipole_torque(mi, b.m, r);
      }
    if (field_.active()) {
      ti += mi.cross(field_.B(xi, t));
      if (!field_.uniform()) fi += field_.force(mi, xi, t);
    }
    for (int d = 0; d < 3; ++d) {
      f[i][d] += fi[d];
      torque[i][d] += ti[d];
    }
  }
}

}  // namespace maic::dem_lammps
