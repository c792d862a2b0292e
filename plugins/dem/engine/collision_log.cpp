// The collision log of a System: the record of a contact closed when it ends (kept per thread
// during a run), the merge of the threads' records in one order for any thread count, and the
// counts per pair type.
#include <algorithm>
#include <iterator>

#include "engine/system.hpp"

namespace maic::dem {

void System::end_contact(std::vector<EndedContact>& ended, long stepno, double t, int i, int j,
                         int wall, const ContactLog& lg, double vn_end, const PairCoeffs& c) const {
  const int n = size();
  const std::uint64_t stride = static_cast<std::uint64_t>(n) + 6;
  const std::uint64_t second = static_cast<std::uint64_t>(j >= 0 ? j : n + wall);
  EndedContact e{stepno, static_cast<std::uint64_t>(i) * stride + second, {}};
  CollisionRecord& r = e.record;
  r.i = i;
  r.j = j;
  r.wall = wall;
  r.pair_type = pair_type(particles_.species[i], j >= 0 ? particles_.species[j] : -1);
  r.t_start = lg.t_start;
  // the time of non-zero force (t: the first step found apart); a re-contact inside the dent
  // belongs to the same collision, whose history (alpha_max) it continues
  r.duration = (lg.t_force_end > lg.t_start ? lg.t_force_end : t) - lg.t_start;
  r.normal_velocity = lg.vn_impact;
  r.max_normal_force = lg.max_fn;
  r.max_overlap = lg.max_overlap;
  r.max_tangential_force = lg.max_ft;
  r.rebound_velocity = vn_end;
  r.reduced_mass = c.m_eff;
  r.effective_radius = c.r_eff;
  ended.push_back(std::move(e));
}

// contacts that ended, in a fixed order (step, then pair or wall)
void System::merge_ended_contacts(std::size_t threads) {
  std::vector<std::vector<EndedContact>>& ended = scratch_.ended;
  std::size_t total = 0;
  for (std::size_t k = 0; k < threads; ++k) total += ended[k].size();
  if (total == 0) return;
  std::vector<EndedContact> all;
  all.reserve(total);
  for (std::size_t k = 0; k < threads; ++k) {
    all.insert(all.end(), std::make_move_iterator(ended[k].begin()),
               std::make_move_iterator(ended[k].end()));
    ended[k].clear();
  }
  std::sort(all.begin(), all.end(), [](const EndedContact& a, const EndedContact& b) {
    return a.step != b.step ? a.step < b.step : a.key < b.key;
  });
  for (auto& e : all) collisions_.push_back(std::move(e.record));
}

std::map<std::string, long> System::collision_counts(double t0, double t1) const {
  std::map<std::string, long> m;
  for (const auto& r : collisions_)
    if (r.t_start >= t0 && r.t_start < t1) ++m[r.pair_type];
  return m;
}

}  // namespace maic::dem
