#include "engine/contact_tracker.hpp"

#include <algorithm>
#include <array>

#include "engine/all_gather.hpp"

namespace maic::dem_lammps {

void ContactTracker::see(const ContactKey& k, long step, double fn, double ft, double overlap,
                         double vn) {
  Entry& e = open_[k];  // may exist already, made by shear() this step
  if (e.seen < 0) {
    e.s.step0 = step;
    e.s.vn_in = vn;
    opened_.push_back(k);
  }
  e.seen = step;
  e.s.fn_max = std::max(e.s.fn_max, fn);
  e.s.ft_max = std::max(e.s.ft_max, ft);
  e.s.ov_max = std::max(e.s.ov_max, overlap);
  e.s.vn_last = vn;
}

namespace {

constexpr int kStateDoubles = 12;  // key (2), step0, the five values, seen-step, shear (3)

}  // namespace

void ContactTracker::exchange(MPI_Comm comm, long step) {
  // lost here: open and not seen at this step
  std::vector<double> lost, opened;
  for (auto it = open_.begin(); it != open_.end();) {
    if (it->second.seen == step) {
      ++it;
      continue;
    }
    const ContactState& s = it->second.s;
    lost.insert(lost.end(),
                {double(it->first.first), double(it->first.second), double(s.step0), s.vn_in,
                 s.fn_max, s.ft_max, s.ov_max, s.vn_last, double(it->second.seen)});
    it = open_.erase(it);
  }
  for (const ContactKey& k : opened_)
    opened.insert(opened.end(), {double(k.first), double(k.second)});
  opened_.clear();
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  if (ranks == 1) {  // nothing to hand over
    for (std::size_t q = 0; q < lost.size(); q += kStateDoubles) {
      EndedContact e;
      e.key = {int(lost[q]), int(lost[q + 1])};
      e.state = {long(lost[q + 2]), lost[q + 3], lost[q + 4],
                 lost[q + 5],       lost[q + 6], lost[q + 7]};
      e.step_end = step;
      lost_.push_back(e);
    }
    return;
  }
  const std::vector<double> all_lost = all_gather(comm, lost);
  const std::vector<double> all_opened = all_gather(comm, opened);
  std::map<ContactKey, std::size_t> lost_at;  // key -> offset in all_lost
  for (std::size_t q = 0; q < all_lost.size(); q += kStateDoubles)
    lost_at[{int(all_lost[q]), int(all_lost[q + 1])}] = q;
  std::vector<ContactKey> opened_anywhere;
  for (std::size_t q = 0; q < all_opened.size(); q += 2)
    opened_anywhere.push_back({int(all_opened[q]), int(all_opened[q + 1])});
  std::sort(opened_anywhere.begin(), opened_anywhere.end());
  // a contact this rank opened that another rank lost: handed over, its history continues
  for (std::size_t q = 0; q < opened.size(); q += 2) {
    const ContactKey k{int(opened[q]), int(opened[q + 1])};
    auto f = lost_at.find(k);
    if (f == lost_at.end()) continue;
    const double* d = &all_lost[f->second];
    ContactState& s = open_[k].s;
    s.step0 = long(d[2]);
    s.vn_in = d[3];
    s.fn_max = std::max(s.fn_max, d[4]);
    s.ft_max = std::max(s.ft_max, d[5]);
    s.ov_max = std::max(s.ov_max, d[6]);
    // the history the other rank carried (one step older than this rank's fresh one: the
    // replica's tangential force at the hand-over step alone misses an increment)
    for (int c = 0; c < 3; ++c) s.shear[c] = d[9 + c];
  }
  // a contact this rank lost that no rank opened: ended
  for (std::size_t q = 0; q < lost.size(); q += kStateDoubles) {
    const ContactKey k{int(lost[q]), int(lost[q + 1])};
    if (std::binary_search(opened_anywhere.begin(), opened_anywhere.end(), k)) continue;
    EndedContact e;
    e.key = k;
    e.state = {long(lost[q + 2]), lost[q + 3], lost[q + 4], lost[q + 5], lost[q + 6], lost[q + 7]};
    e.step_end = step;
    lost_.push_back(e);
  }
}

}  // namespace maic::dem_lammps
