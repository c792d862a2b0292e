#include "engine/granular_state.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "engine/binary_io.hpp"

namespace maic::dem {

GranularStateAverage::GranularStateAverage(const Params& p, int cells) : cells_(cells) {
  for (const auto& s : p.species) radius_.push_back(s.radius);
  z0_ = p.box_lo.z();
  dz_ = (p.box_hi.z() - p.box_lo.z()) / cells;
  area_ = (p.box_hi.x() - p.box_lo.x()) * (p.box_hi.y() - p.box_lo.y());
  count_.assign(radius_.size() * static_cast<std::size_t>(cells), 0.0);
  fluct_.assign(count_.size(), 0.0);
  dof_.assign(count_.size(), 0.0);
}

void GranularStateAverage::sample(const System& sys) {
  const std::size_t slots = count_.size();
  std::vector<double> n(slots, 0.0);
  std::vector<Eigen::Vector3d> sum(slots, Eigen::Vector3d::Zero());
  std::vector<std::size_t> slot(static_cast<std::size_t>(sys.size()));
  for (int i = 0; i < sys.size(); ++i) {
    const int c = std::clamp(static_cast<int>((sys.position(i).z() - z0_) / dz_), 0, cells_ - 1);
    const std::size_t k = static_cast<std::size_t>(sys.species_of(i) * cells_ + c);
    slot[static_cast<std::size_t>(i)] = k;
    n[k] += 1;
    sum[k] += sys.velocity(i);
  }
  for (int i = 0; i < sys.size(); ++i) {
    const std::size_t k = slot[static_cast<std::size_t>(i)];
    fluct_[k] += (sys.velocity(i) - sum[k] / n[k]).squaredNorm();
  }
  for (std::size_t k = 0; k < slots; ++k) {
    count_[k] += n[k];
    dof_[k] += std::max(0.0, n[k] - 1);
  }
  ++samples_;
}

std::vector<GranularStateAverage::Row> GranularStateAverage::rows() const {
  std::vector<Row> out;
  const double volume = area_ * dz_;
  for (std::size_t s = 0; s < radius_.size(); ++s)
    for (int c = 0; c < cells_; ++c) {
      const std::size_t k = s * static_cast<std::size_t>(cells_) + static_cast<std::size_t>(c);
      Row r;
      r.species = static_cast<int>(s);
      r.cell = c;
      r.z_low = z0_ + c * dz_;
      r.z_high = r.z_low + dz_;
      r.volume = volume;
      r.number_density = samples_ > 0 ? count_[k] / (samples_ * volume) : 0.0;
      const double r3 = radius_[s] * radius_[s] * radius_[s];
      r.solid_fraction = r.number_density * 4.0 / 3.0 * std::numbers::pi * r3;
      r.granular_temperature = dof_[k] > 0 ? fluct_[k] / (3 * dof_[k]) : 0.0;
      out.push_back(r);
    }
  return out;
}

void GranularStateAverage::save(std::ostream& os) const {
  bin::write_pod(os, static_cast<std::int32_t>(samples_));
  bin::write_vec(os, count_);
  bin::write_vec(os, fluct_);
  bin::write_vec(os, dof_);
}

void GranularStateAverage::load(std::istream& is) {
  std::int32_t n = 0;
  bin::read_pod(is, n);
  std::vector<double> c, f, d;
  bin::read_vec(is, c);
  bin::read_vec(is, f);
  bin::read_vec(is, d);
  if (c.size() != count_.size() || f.size() != fluct_.size() || d.size() != dof_.size())
    throw std::runtime_error("dem: checkpoint of a granular state with other species or cells");
  samples_ = n;
  count_ = std::move(c);
  fluct_ = std::move(f);
  dof_ = std::move(d);
}

}  // namespace maic::dem
