#include "engine/contact_tracker.hpp"

#include <algorithm>
#include <array>

#include "engine/all_gather.hpp"

namespace maic::dem_lammps {

ContactTracker::Entry& ContactTracker::find_or_add(const ContactKey& k) {
  if (static_cast<std::size_t>(k.first) >= by_first_.size())
    by_first_.resize(static_cast<std::size_t>(k.first) + 1);
  auto& partners = by_first_[static_cast<std::size_t>(k.first)];
  for (const auto& [b, slot] : partners)
    if (b == k.second) return entry_[slot];
  std::size_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
  } else {
    slot = key_.size();
    key_.emplace_back();
    entry_.emplace_back();
  }
  key_[slot] = k;
  entry_[slot] = Entry{};
  partners.emplace_back(k.second, slot);
  ++open_count_;
  return entry_[slot];
}

void ContactTracker::drop(std::size_t slot) {
  auto& partners = by_first_[static_cast<std::size_t>(key_[slot].first)];
  for (std::size_t q = 0; q < partners.size(); ++q)
    if (partners[q].second == slot) {
      partners[q] = partners.back();
      partners.pop_back();
      break;
    }
  key_[slot].first = -1;
  free_.push_back(slot);
  --open_count_;
}

ContactTracker::Entry& ContactTracker::touch(const ContactKey& k, long step, double vn) {
  Entry& e = find_or_add(k);
  if (e.seen < 0) {
    e.s.step0 = step;
    e.s.vn_in = vn;
    opened_.push_back(k);
  }
  e.seen = step;
  return e;
}

namespace {

constexpr int kStateDoubles = 12;  // key (2), step0, the five values, seen-step, shear (3)

}  // namespace

void ContactTracker::exchange(MPI_Comm comm, long step) {
  // lost here: open and not seen at this step
  std::vector<double> lost, opened;
  for (std::size_t slot = 0; slot < key_.size(); ++slot) {
    if (key_[slot].first < 0 || entry_[slot].seen == step) continue;
    const ContactState& s = entry_[slot].s;
    lost.insert(lost.end(), {double(key_[slot].first), double(key_[slot].second), double(s.step0),
                             s.vn_in, s.fn_max, s.ft_max, s.ov_max, s.vn_last,
                             double(entry_[slot].seen), s.shear[0], s.shear[1], s.shear[2]});
    drop(slot);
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
    ContactState& s = find_or_add(k).s;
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
