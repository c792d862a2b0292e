// The collision log of a LAMMPS run, built at every step from the contacts each rank sees
// (device.cpp reads them from LAMMPS), in dem.device's records (dem::CollisionRecord): first
// touch, impact and rebound normal speeds, peak normal and tangential force and overlap, all
// per step, none sampled at an interval.
//
// Why the exchange at every step: under domain decomposition a contact is seen by one rank, but
// which one can change when LAMMPS re-neighbours (atoms migrate, a pair across two ranks moves
// to the other's list). A contact that vanishes on one rank while the same pair appears on
// another at the same step was handed over, not ended: the ranks share, every step, the keys
// they opened and the contacts they lost, and a lost contact opened elsewhere continues there
// with its history. A contact ends only when no rank sees it.
#pragma once

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace maic::dem_lammps {

// A pair of particles (a < b, 0-based particle indices) or a particle and a wall (b = -1 - wall)
using ContactKey = std::pair<int, int>;

struct ContactState {
  long step0 = 0;        // the first step in contact
  double vn_in = 0.0;    // approach speed along the normal at first touch [m/s]
  double fn_max = 0.0;   // [N]
  double ft_max = 0.0;   // [N]
  double ov_max = 0.0;   // [m]
  double vn_last = 0.0;  // approach speed at the last step in contact [m/s]
  // the pair's shear displacement for the replica of LAMMPS's tangential force, in the frame of
  // the lower particle index (granular_replica.hpp) [m]
  double shear[3] = {0.0, 0.0, 0.0};
};

struct EndedContact {
  ContactKey key;
  ContactState state;
  long step_end = 0;    // the first step found apart
  double vn_end = 0.0;  // separation speed then [m/s] (> 0 separating)
};

class ContactTracker {
 public:
  struct Entry {
    ContactState s;
    long seen = -1;  // the step it was last seen
  };
  // Contact k at this step, approach speed along the normal vn (> 0 approaching): its entry,
  // opened (first step, impact speed, a zero shear) if new; then record() its values. One
  // lookup a contact and step: the pair loop runs this for every contact of every step.
  Entry& touch(const ContactKey& k, long step, double vn);
  // The step's normal force fn (repulsive > 0), |F_t| and overlap of a touched entry.
  static void record(Entry& e, double fn, double ft, double overlap, double vn) {
    e.s.fn_max = std::max(e.s.fn_max, fn);
    e.s.ft_max = std::max(e.s.ft_max, ft);
    e.s.ov_max = std::max(e.s.ov_max, overlap);
    e.s.vn_last = vn;
  }
  void see(const ContactKey& k, long step, double fn, double ft, double overlap, double vn) {
    record(touch(k, step, vn), fn, ft, overlap, vn);
  }
  // After a step's see() calls on every rank (collective over comm): the contacts this rank
  // saw before and not at this step, and that no rank opened at it, end. Their separation speed
  // comes from sep(key, &v) when the rank can still see both particles, else from vn_last.
  template <class Sep>
  void end_step(MPI_Comm comm, long step, Sep&& sep, std::vector<EndedContact>& ended) {
    exchange(comm, step);
    for (auto& e : lost_) {
      double v = 0.0;
      e.vn_end = sep(e.key, &v) ? v : -e.state.vn_last;
      ended.push_back(e);
    }
    lost_.clear();
  }
  std::size_t open() const { return open_count_; }

 private:
  void exchange(MPI_Comm comm, long step);
  Entry& find_or_add(const ContactKey& k);
  void drop(std::size_t slot);
  // The open contacts in slots (a freed slot is reused), found through the list of each
  // contact's first particle (its few partners and walls, scanned): a lookup is a short scan of
  // lines the pair loop has just touched, where a hash map's was a fifth of a dense step (perf).
  // The order of the slots decides nothing: the ended contacts are sorted when gathered.
  std::vector<ContactKey> key_;  // per slot; first = -1: free
  std::vector<Entry> entry_;     // per slot
  std::vector<std::size_t> free_;
  std::vector<std::vector<std::pair<int, std::size_t>>> by_first_;  // partner, slot
  std::size_t open_count_ = 0;
  std::vector<ContactKey> opened_;  // keys new on this rank at this step
  std::vector<EndedContact> lost_;
};

}  // namespace maic::dem_lammps
