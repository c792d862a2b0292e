// Read-only views of a System's state: energies, the overlapping pairs (from the list and by
// brute force, which the tests compare), and the per-species diagnostics.
#include <algorithm>

#include "engine/system.hpp"

namespace maic::dem {

double System::kinetic_energy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i)
    e += 0.5 * properties_.mass[i] * particles_.velocity[i].squaredNorm();
  return e;
}
double System::rotational_energy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i)
    e += 0.5 * properties_.inertia[i] * particles_.omega[i].squaredNorm();
  return e;
}
double System::gravity_energy() const {
  double e = 0.0;
  for (int i = 0; i < size(); ++i)
    e -= properties_.mass[i] * params_.gravity.dot(particles_.position[i]);
  return e;
}
double System::contact_energy() const {
  const std::vector<Eigen::Vector3d>& x = particles_.position;
  const std::vector<double>& rad = properties_.radius;
  const std::vector<int>& sp = particles_.species;
  double e = 0.0;
  for (std::size_t k = 0; k < pairs_.i.size(); ++k) {
    const int i = pairs_.i[k], j = pairs_.j[k];
    const double alpha = rad[i] + rad[j] - (x[j] - x[i]).norm();
    if (alpha > 0.0)
      e += normal_elastic_energy(params_, pair_coeffs(sp[i], sp[j]), pairs_.history[k], alpha);
  }
  for (int i = 0; i < size(); ++i)
    for (int w = 0; w < 6; ++w) {
      const int ax = w / 2;
      const double dist = (w % 2) ? params_.box_hi[ax] - x[i][ax] : x[i][ax] - params_.box_lo[ax];
      const double alpha = rad[i] - dist;
      if (alpha > 0.0)
        e += normal_elastic_energy(params_, pair_coeffs(sp[i], -1),
                                   walls_.history[6 * static_cast<std::size_t>(i) + w], alpha);
    }
  return e;
}

std::vector<std::pair<int, int>> System::contact_pairs() const {
  const std::vector<Eigen::Vector3d>& x = particles_.position;
  const std::vector<double>& rad = properties_.radius;
  std::vector<std::pair<int, int>> out;
  for (std::size_t k = 0; k < pairs_.i.size(); ++k) {
    const int i = pairs_.i[k], j = pairs_.j[k];
    if ((x[j] - x[i]).norm() < rad[i] + rad[j]) out.emplace_back(i, j);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> System::contact_pairs_brute_force() const {
  const std::vector<Eigen::Vector3d>& x = particles_.position;
  const std::vector<double>& rad = properties_.radius;
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < size(); ++i)
    for (int j = i + 1; j < size(); ++j)
      if ((x[j] - x[i]).norm() < rad[i] + rad[j]) out.emplace_back(i, j);
  return out;
}

std::vector<std::vector<double>> System::number_density(int ncells) const {
  const auto ns = static_cast<std::size_t>(species_count_);
  const std::vector<int>& sp = particles_.species;
  std::vector<std::vector<double>> nd(ns,
                                      std::vector<double>(static_cast<std::size_t>(ncells), 0.0));
  std::vector<long> tot(ns, 0);
  const double lz = params_.box_hi.z() - params_.box_lo.z();
  for (int i = 0; i < size(); ++i) {
    const int c = std::clamp(
        static_cast<int>((particles_.position[i].z() - params_.box_lo.z()) / lz * ncells), 0,
        ncells - 1);
    nd[sp[i]][c] += 1.0;
    ++tot[sp[i]];
  }
  for (int s = 0; s < species_count_; ++s)
    if (tot[s] > 0)
      for (auto& v : nd[s]) v /= static_cast<double>(tot[s]);
  return nd;
}

namespace {

// the mean of |a_i| over the particles of each species (0 for a species without particles)
std::vector<double> mean_norm(const std::vector<Eigen::Vector3d>& a, const std::vector<int>& sp,
                              int ns) {
  std::vector<double> m(static_cast<std::size_t>(ns), 0.0), c(static_cast<std::size_t>(ns), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    m[sp[i]] += a[i].norm();
    c[sp[i]] += 1.0;
  }
  for (int s = 0; s < ns; ++s) m[s] = c[s] > 0 ? m[s] / c[s] : 0.0;
  return m;
}

}  // namespace

std::vector<double> System::mean_speed() const {
  return mean_norm(particles_.velocity, particles_.species, species_count_);
}

std::vector<double> System::mean_omega() const {
  return mean_norm(particles_.omega, particles_.species, species_count_);
}

}  // namespace maic::dem
