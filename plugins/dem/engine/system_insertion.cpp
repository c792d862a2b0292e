// Putting particles into a System: explicit placement, and random sequential addition (seeded,
// portable: the same seed gives the same bed on any platform).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

using detail::kPi;

namespace {

// uniform double in [0, 1) from a 64-bit engine (portable, unlike std::uniform_real_distribution)
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {  // splitmix64 (Steele, Lea & Flood 2014)
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// The placed spheres in cells at least as wide as the largest diameter with its clearance, so
// that a candidate is tested against the 27 cells around it only.
class PlacementGrid {
 public:
  PlacementGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& L, double cell_size) : lo_(lo) {
    for (int d = 0; d < 3; ++d) {
      nc_[d] = std::max(1, static_cast<int>(L[d] / cell_size));
      cl_[d] = L[d] / nc_[d];
    }
    cells_.resize(static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2]);
  }
  void add(const Eigen::Vector3d& x, int i) {
    int c[3];
    cell(x, c);
    cells_[id(c)].push_back(i);
  }
  // no placed sphere j closer to x than (r + R_j)(1 + gap)
  bool clear(const Eigen::Vector3d& x, double r, double gap, const std::vector<Eigen::Vector3d>& xs,
             const std::vector<double>& rad) const {
    int c[3];
    cell(x, c);
    for (int cz = std::max(0, c[2] - 1); cz <= std::min(nc_[2] - 1, c[2] + 1); ++cz)
      for (int cy = std::max(0, c[1] - 1); cy <= std::min(nc_[1] - 1, c[1] + 1); ++cy)
        for (int cx = std::max(0, c[0] - 1); cx <= std::min(nc_[0] - 1, c[0] + 1); ++cx) {
          const int cc[3] = {cx, cy, cz};
          for (int j : cells_[id(cc)]) {
            const double dmin = (r + rad[j]) * (1.0 + gap);
            if ((x - xs[j]).squaredNorm() < dmin * dmin) return false;
          }
        }
    return true;
  }

 private:
  void cell(const Eigen::Vector3d& x, int* c) const {
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp(static_cast<int>((x[d] - lo_[d]) / cl_[d]), 0, nc_[d] - 1);
  }
  int id(const int* c) const { return (c[2] * nc_[1] + c[1]) * nc_[0] + c[0]; }
  Eigen::Vector3d lo_;
  int nc_[3];
  double cl_[3];
  std::vector<std::vector<int>> cells_;
};

// random orientation (Shoemake 1992), three uniform draws
Eigen::Quaterniond random_orientation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  return Eigen::Quaterniond(
      std::sqrt(u1) * std::cos(2 * kPi * u3), std::sqrt(1 - u1) * std::sin(2 * kPi * u2),
      std::sqrt(1 - u1) * std::cos(2 * kPi * u2), std::sqrt(u1) * std::sin(2 * kPi * u3));
}

}  // namespace

void System::insert(const std::vector<ParticleInit>& ps) {
  for (const auto& pi : ps) {
    const Species& sp = params_.species.at(static_cast<std::size_t>(pi.species));
    Eigen::Vector3d mb = Eigen::Vector3d::Zero();
    if (sp.dipole != 0.0) {
      if (pi.dipole_dir.norm() == 0.0) throw std::invalid_argument("dem: zero dipole direction");
      mb = sp.dipole * pi.dipole_dir.normalized();  // body frame = space frame at q = 1
    }
    add_particle(pi.species, pi.x, pi.v, pi.omega, Eigen::Quaterniond::Identity(), mb);
  }
}

void System::insert_random(const std::vector<int>& counts, std::uint64_t seed, double phi_limit,
                           long max_attempts) {
  const Params& p = params_;
  const std::vector<double>& rad = properties_.radius;
  if (static_cast<int>(counts.size()) != species_count_)
    throw std::invalid_argument("dem: insert_random needs one count per species");
  const Eigen::Vector3d L = p.box_hi - p.box_lo;
  const double vol = L.prod();
  double vs = 0.0, rmax = 0.0;
  for (int s = 0; s < species_count_; ++s) {
    const double r = p.species[s].radius;
    vs += counts[s] * 4.0 / 3.0 * kPi * r * r * r;
    if (counts[s] > 0) rmax = std::max(rmax, r);
  }
  for (int i = 0; i < size(); ++i) vs += 4.0 / 3.0 * kPi * rad[i] * rad[i] * rad[i];
  if (vs / vol > phi_limit) {
    std::ostringstream os;
    os << "dem: insert_random: requested solid fraction " << vs / vol
       << " exceeds the packing limit " << phi_limit
       << " for random sequential placement (enlarge the box or reduce the counts)";
    throw std::runtime_error(os.str());
  }
  for (int i = 0; i < size(); ++i) rmax = std::max(rmax, rad[i]);
  const double gap = 0.02;  // clearance as a fraction of the sum of radii (as gen_dem.py)
  PlacementGrid grid(p.box_lo, L, 2.0 * rmax * (1.0 + gap));
  for (int i = 0; i < size(); ++i) grid.add(particles_.position[i], i);
  std::vector<int> order(static_cast<std::size_t>(species_count_));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return p.species[a].radius > p.species[b].radius; });
  Rng rng{seed};
  for (int s : order) {
    const double r = p.species[s].radius;
    const double rw = r * (1.0 + gap);
    for (int d = 0; d < 3; ++d)
      if (L[d] <= 2.0 * rw)
        throw std::runtime_error("dem: insert_random: species '" + p.species[s].name +
                                 "' does not fit in the box");
    for (int k = 0; k < counts[s]; ++k) {
      bool placed = false;
      for (long a = 0; a < max_attempts && !placed; ++a) {
        Eigen::Vector3d x;
        for (int d = 0; d < 3; ++d) x[d] = p.box_lo[d] + rw + rng.uniform() * (L[d] - 2.0 * rw);
        if (!grid.clear(x, r, gap, particles_.position, rad)) continue;
        const Eigen::Quaterniond q = random_orientation(rng);  // the dipole is the body z axis
        add_particle(s, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q,
                     Eigen::Vector3d(0.0, 0.0, p.species[s].dipole));
        grid.add(x, size() - 1);
        placed = true;
      }
      if (!placed) {
        std::ostringstream os;
        os << "dem: insert_random: could not place particle " << k + 1 << " of " << counts[s]
           << " of species '" << p.species[s].name << "' in " << max_attempts
           << " attempts (random sequential placement jammed)";
        throw std::runtime_error(os.str());
      }
    }
  }
}

}  // namespace maic::dem
