// Device::gather_collisions: every rank's ended contacts as dem.device's records, on every
// rank, in one order whatever the rank count (end step, then particle, then partner).
#include <algorithm>
#include <tuple>

#include "engine/all_gather.hpp"
#include "engine/device.hpp"

namespace maic::dem_lammps {

namespace {

constexpr int kFields = 10;  // a, b, step0, step_end, vn_in, fn, ft, overlap, vn_end, (pad)

}  // namespace

void Device::gather_collisions() {
  std::vector<double> mine;
  for (const EndedContact& e : ended_)
    mine.insert(mine.end(), {double(e.key.first), double(e.key.second), double(e.state.step0),
                             double(e.step_end), e.state.vn_in, e.state.fn_max, e.state.ft_max,
                             e.state.ov_max, e.vn_end, 0.0});
  ended_.clear();
  const std::vector<double> all = all_gather(comm_, mine);
  std::vector<const double*> rec;
  for (std::size_t q = 0; q < all.size(); q += kFields) rec.push_back(&all[q]);
  std::sort(rec.begin(), rec.end(), [](const double* x, const double* y) {
    return std::tie(x[3], x[0], x[1]) < std::tie(y[3], y[0], y[1]);
  });
  const double dt = params().dt;
  for (const double* d : rec) {
    dem::CollisionRecord r;
    r.i = int(d[0]);
    const int b = int(d[1]);
    r.j = b >= 0 ? b : -1;
    r.wall = b >= 0 ? -1 : -1 - b;
    const int si = species_[r.i], sj = b >= 0 ? species_[b] : -1;
    r.pair_type = layout_.pair_type(si, sj);
    r.t_start = d[2] * dt;
    r.duration = (d[3] - d[2]) * dt;
    r.normal_velocity = d[4];
    r.max_normal_force = d[5];
    r.max_tangential_force = d[6];
    r.max_overlap = d[7];
    r.rebound_velocity = d[8];
    const dem::PairCoeffs& c = layout_.pair_coeffs(si, sj);
    r.reduced_mass = c.m_eff;
    r.effective_radius = c.r_eff;
    collisions_.push_back(std::move(r));
  }
}

}  // namespace maic::dem_lammps
