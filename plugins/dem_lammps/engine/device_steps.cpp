// Device::on_step: a step's contacts, read from LAMMPS inside fix external's callback (after
// the forces and the walls' post_force, before the final velocity update), into the tracker.
//
// What a step sees: positions x(t + dt), the half-step velocities v(t + dt/2) that LAMMPS's
// contact forces of that step were computed with, and those forces. The logged impact and
// rebound speeds are normal components of those velocities.
#include <lammps/library.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/device.hpp"

namespace maic::dem_lammps {

namespace {

double** atom_array(void* h, const char* name) {
  return static_cast<double**>(lammps_extract_atom(h, name));
}

}  // namespace

void Device::on_step(std::int64_t step, int nlocal, double** f) {
  for (int i = 0; i < nlocal; ++i) f[i][0] = f[i][1] = f[i][2] = 0.0;  // fix external's own forces
  void* h = session_->handle();
  // particle index -> local or ghost index (local preferred), for the pairs' second atoms
  const int nghost = *static_cast<int*>(lammps_extract_global(h, "nghost"));
  const int* tag = static_cast<const int*>(lammps_extract_atom(h, "id"));
  // (only the entries set last step are cleared: a rank's work a step stays its own share of the
  // bed, not the whole bed's count)
  if (local_of_.size() != static_cast<std::size_t>(n_)) local_of_.assign(n_, -1);
  for (int q : local_set_) local_of_[q] = -1;
  local_set_.clear();
  for (int k = nlocal + nghost - 1; k >= 0; --k) {
    local_of_[tag[k] - 1] = k;
    local_set_.push_back(tag[k] - 1);
  }
  apply_magnets(static_cast<long>(step), nlocal, f);
  // A run's setup calls back at the step the last run ended on, whose contacts were read then;
  // the very first call is the first run's setup, where LAMMPS leaves the shear history as it
  // is (pair_granular.cpp: historyupdate is off during setup).
  if (static_cast<long>(step) <= last_tracked_) return;
  const bool update = last_tracked_ >= 0;
  last_tracked_ = static_cast<long>(step);
  if (reading_ == ContactReading::Computes)
    see_pairs(static_cast<long>(step));
  else
    see_pairs_from_list(static_cast<long>(step), update);
  see_walls(static_cast<long>(step), nlocal);
  end_contacts(static_cast<long>(step));
}

// The particle pairs in contact: compute pair/local (distance, LAMMPS's normal force, |F_t|)
// row by row with compute property/local (the ids); both list the pairs within the radii's sum
// of the same neighbour list build, in the same order (checked: the distance of each row must
// be that of the two atoms it names).
void Device::see_pairs(long step) {
  void* h = session_->handle();
  auto* rows = static_cast<int*>(lammps_extract_compute(h, "contacts", 2, 4));
  auto* id_rows = static_cast<int*>(lammps_extract_compute(h, "contact_ids", 2, 4));
  if (!rows || !id_rows || *rows != *id_rows)
    throw std::runtime_error("dem.lammps: LAMMPS's contact computes disagree on the contacts");
  if (*rows == 0) return;
  // LMP_TYPE_ARRAY with more than one column; a one-row local array is still an array
  auto** c = static_cast<double**>(lammps_extract_compute(h, "contacts", 2, 2));
  auto** ids = static_cast<double**>(lammps_extract_compute(h, "contact_ids", 2, 2));
  double** x = atom_array(h, "x");
  double** v = atom_array(h, "v");
  for (int r = 0; r < *rows; ++r) {
    int a = static_cast<int>(ids[r][0]) - 1, b = static_cast<int>(ids[r][1]) - 1;
    if (a > b) std::swap(a, b);
    const int ia = local_of_[a], ib = local_of_[b];
    if (ia < 0 || ib < 0)
      throw std::runtime_error("dem.lammps: a contact's atom is not on its rank");
    const Eigen::Vector3d xa(x[ia][0], x[ia][1], x[ia][2]), xb(x[ib][0], x[ib][1], x[ib][2]);
    const Eigen::Vector3d va(v[ia][0], v[ia][1], v[ia][2]), vb(v[ib][0], v[ib][1], v[ib][2]);
    const double dist = (xa - xb).norm();
    if (std::abs(dist - c[r][0]) > 1e-9 * dist)
      throw std::runtime_error("dem.lammps: LAMMPS's contact rows do not align (distance " +
                               std::to_string(c[r][0]) + " against " + std::to_string(dist) + ")");
    const Eigen::Vector3d n = (xa - xb) / dist;  // from b to a
    const double overlap =
        params().species[species_[a]].radius + params().species[species_[b]].radius - dist;
    tracker_.see({a, b}, step, c[r][1], c[r][2], overlap, -(va - vb).dot(n));
  }
}

// The particle pairs in contact, over the pair style's own neighbour list (i local, j local or
// ghost), each contact's forces from the replica of LAMMPS's law with the shear history the
// tracker keeps in the lower index's frame.
void Device::see_pairs_from_list(long step, bool update) {
  void* h = session_->handle();
  const int list = lammps_find_pair_neighlist(h, "granular", 1, 0, 0);
  if (list < 0) throw std::runtime_error("dem.lammps: pair granular's neighbour list not found");
  const int ns = static_cast<int>(params().species.size());
  const int* tag = static_cast<const int*>(lammps_extract_atom(h, "id"));
  const int* type = static_cast<const int*>(lammps_extract_atom(h, "type"));
  const double* radius = static_cast<const double*>(lammps_extract_atom(h, "radius"));
  const double* rmass = static_cast<const double*>(lammps_extract_atom(h, "rmass"));
  double** x = atom_array(h, "x");
  double** v = atom_array(h, "v");
  double** w = atom_array(h, "omega");
  const double dt = params().dt;
  auto vec = [](double** a, int k) { return Eigen::Vector3d(a[k][0], a[k][1], a[k][2]); };
  constexpr int kNeighMask = 0x3FFFFFFF;  // lmptype.h: the special-bond bits off
  for (int e = 0, n = lammps_neighlist_num_elements(h, list); e < n; ++e) {
    int i = -1, nn = 0;
    int* jl = nullptr;
    lammps_neighlist_element_neighbors(h, list, e, &i, &nn, &jl);
    for (int k = 0; k < nn; ++k) {
      const int j = jl[k] & kNeighMask;
      const Eigen::Vector3d xi = vec(x, i), xj = vec(x, j);
      const double rs = radius[i] + radius[j];
      if ((xi - xj).squaredNorm() >= rs * rs) continue;
      int a = tag[i] - 1, b = tag[j] - 1;
      const double sign = a < b ? 1.0 : -1.0;  // the history in the lower index's frame
      if (a > b) std::swap(a, b);
      const double dist = (xi - xj).norm();
      const Eigen::Vector3d nrm = sign * (xi - xj) / dist;  // from b to a
      const Eigen::Vector3d va = sign > 0 ? vec(v, i) : vec(v, j);
      const Eigen::Vector3d vb = sign > 0 ? vec(v, j) : vec(v, i);
      const double vn = -(va - vb).dot(nrm);
      ContactTracker::Entry& entry = tracker_.touch({a, b}, step, vn);
      double* sh = entry.s.shear;
      Eigen::Vector3d hist = sign * Eigen::Vector3d(sh[0], sh[1], sh[2]);
      const ReplicaResult r = replica_contact(replica_[(type[i] - 1) * ns + (type[j] - 1)], xi, xj,
                                              vec(v, i), vec(v, j), vec(w, i), vec(w, j), radius[i],
                                              radius[j], rmass[i], rmass[j], hist, dt, update);
      for (int c = 0; c < 3; ++c) sh[c] = sign * hist[c];
      ContactTracker::record(entry, r.fn, r.ft, rs - dist, vn);
    }
  }
}

// The walls: fix wall/gran's per-atom contact arrays (flag, the wall's force on the atom, the
// contact point, the radius), one fix per species and axis; the normal is from the contact
// point to the centre.
void Device::see_walls(long step, int nlocal) {
  void* h = session_->handle();
  const dem::Params& p = params();
  const int ns = static_cast<int>(p.species.size());
  const int* tag = static_cast<const int*>(lammps_extract_atom(h, "id"));
  double** x = atom_array(h, "x");
  double** v = atom_array(h, "v");
  for (int s = 0; s < ns; ++s)
    for (int d = 0; d < 3; ++d) {
      const std::string id = "wall" + std::to_string(s + 1) + "_" + std::to_string(d);
      auto** w = static_cast<double**>(lammps_extract_fix(h, id.c_str(), 1, 2, 0, 0));
      if (!w) continue;
      for (int i = 0; i < nlocal; ++i) {
        if (w[i][0] == 0.0) continue;
        const Eigen::Vector3d xi(x[i][0], x[i][1], x[i][2]), vi(v[i][0], v[i][1], v[i][2]);
        const Eigen::Vector3d cp(w[i][4], w[i][5], w[i][6]), f(w[i][1], w[i][2], w[i][3]);
        const double dist = (xi - cp).norm();
        const Eigen::Vector3d n = (xi - cp) / dist;  // from the wall into the box
        const double fn = f.dot(n);
        const int wall = 2 * d + (cp[d] > 0.5 * (p.box_lo[d] + p.box_hi[d]) ? 1 : 0);
        tracker_.see({tag[i] - 1, -1 - wall}, step, fn, (f - fn * n).norm(), w[i][7] - dist,
                     -vi.dot(n));
      }
    }
}

// Contacts no rank saw at this step end; their separation speed from the atoms' current state
// where this rank still holds both.
void Device::end_contacts(long step) {
  void* h = session_->handle();
  double** x = atom_array(h, "x");
  double** v = atom_array(h, "v");
  auto sep = [&](const ContactKey& k, double* out) {
    const int ia = local_of_[k.first];
    if (ia < 0) return false;
    const Eigen::Vector3d xa(x[ia][0], x[ia][1], x[ia][2]), va(v[ia][0], v[ia][1], v[ia][2]);
    if (k.second >= 0) {
      const int ib = local_of_[k.second];
      if (ib < 0) return false;
      const Eigen::Vector3d xb(x[ib][0], x[ib][1], x[ib][2]), vb(v[ib][0], v[ib][1], v[ib][2]);
      *out = (va - vb).dot((xa - xb).normalized());
    } else {
      const int wall = -1 - k.second, d = wall / 2;
      *out = wall % 2 == 0 ? va[d] : -va[d];  // the wall's normal points into the box
    }
    return true;
  };
  tracker_.end_step(comm_, step, sep, ended_);
}

}  // namespace maic::dem_lammps
