// The neighbour list of a System: rebuilt from the cell search of neighbour_search.hpp when a
// particle has moved more than skin/2, with the contact histories carried over from the old list
// (both lists are sorted by (i, j), so one merge pass finds every surviving pair).
#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

// Called inside advance, whose state is run_: the search reads the positions as 3-vectors.
void System::build_neighbours() {
  run_.position.store(particles_.position);
  const int nth = detail::n_threads(params_, size());
  detail::PairList& next = next_pairs_;
  search_.find(particles_.position, properties_.radius, vdw_range_ + params_.skin, next.i, next.j,
               next.own_begin, nth);
  // the magnets' dipole pairs within the cutoff (advance keeps their positions current)
  if (dipoles_.size() == static_cast<int>(properties_.magnets.size()))
    dipoles_.build_list(params_.skin);
  const std::size_t np = next.i.size(), no = pairs_.i.size();
  next.history.assign(np, ContactHistory{});
  next.log.assign(np, ContactLog{});
  const auto key = [](std::int32_t i, std::int32_t j) {
    return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(j);
  };
  for (std::size_t k = 0, o = 0; k < np && o < no; ++k) {
    const std::uint64_t kn = key(next.i[k], next.j[k]);
    while (o < no && key(pairs_.i[o], pairs_.j[o]) < kn) ++o;
    if (o < no && key(pairs_.i[o], pairs_.j[o]) == kn) {
      next.history[k] = pairs_.history[o];
      next.log[k] = pairs_.log[o];
    }
  }
  next.derive_open();
  std::swap(pairs_, next);  // the old list's buffers become the next build's
  schedule_.threads = 0;    // thread ranges and cross pairs follow the list
  particles_.position_at_build = particles_.position;
  run_.position_at_build = run_.position;
  ++neighbour_builds_;
}

// At the start of advance, where particles_ and run_ are the same state.
bool System::moved_since_build() const {
  const std::vector<Eigen::Vector3d>& x = particles_.position;
  const std::vector<Eigen::Vector3d>& x0 = particles_.position_at_build;
  if (x0.size() != x.size()) return true;
  const double lim = 0.25 * params_.skin * params_.skin;
  for (std::size_t i = 0; i < x.size(); ++i)
    if ((x[i] - x0[i]).squaredNorm() > lim) return true;
  return false;
}

}  // namespace maic::dem
