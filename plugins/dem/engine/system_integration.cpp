// Time integration of a System (velocity Verlet with quaternions, see system.hpp): advance sets
// up a run, runs every step inside one OpenMP region (step_loop, per thread), and then merges
// what the threads collected. The step loop is a template on the normal contact model, chosen
// once per run (advance), so the contact laws are inlined into the loops without a test of the
// model per contact. A step is the pair forces (system_pair_forces.hpp) and, per particle,
// finish_particle (walls, gravity, magnetic forces, second half kick) fused with the next step's
// drift (first half kick, positions, orientations). The particle functions are inlined into the
// loop of force_phase: with the wall function (system_walls.hpp) they are the hot path.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "engine/particle_kernel.hpp"
#include "engine/system.hpp"
#include "engine/system_detail.hpp"
#include "engine/system_pair_forces.hpp"
#include "engine/system_walls.hpp"

namespace maic::dem {

namespace {

// q <- exp(dt w / 2) q for a constant space-frame w over the step. sin and cos of the half
// angle h = |w| dt / 2 by their Taylor series in h^2 (no square root or libm call): to h^4
// below h = 1e-3 and to h^8 below h = 0.05, where the first omitted terms are < 3e-20
// relative, below double rounding; libm above. Every step of a DEM run is in the first range
// (h ~ 1e-4). The product is renormalised by one Newton step for 1/|q| (|q|^2 - 1 is ~1e-16,
// so one step is exact to rounding).
[[gnu::always_inline]] inline void rotate(Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                                          double dt) {
  const double wn2 = w.squaredNorm();
  if (!(wn2 > 0.0)) return;
  const double h2 = 0.25 * dt * dt * wn2;
  double s_over_w, c;  // sin(h) / |w|, cos(h)
  // Horner forms of sin(h)/h and cos(h) (the constants 1/3!, 1/5!, ... as products: the
  // compiler may not turn a division by 6.0 into a multiplication)
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0, s9 = 1.0 / 362880.0;
  constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
  const bool small = h2 < detail::kRotationSeriesLimit;
  if (h2 < 1e-6) {
    s_over_w = 0.5 * dt * (1.0 + h2 * (s3 + h2 * s5));
    c = 1.0 + h2 * (c2 + h2 * c4);
  } else if (small) {
    s_over_w = 0.5 * dt * (1.0 + h2 * (s3 + h2 * (s5 + h2 * (s7 + h2 * s9))));
    c = 1.0 + h2 * (c2 + h2 * (c4 + h2 * (c6 + h2 * c8)));
  } else {
    const double wn = std::sqrt(wn2), h = 0.5 * wn * dt;
    s_over_w = std::sin(h) / wn;
    c = std::cos(h);
  }
  const Eigen::Vector3d ax = w * s_over_w;
  q = Eigen::Quaterniond(c, ax.x(), ax.y(), ax.z()) * q;
  if (small)
    q.coeffs() *= 0.5 * (3.0 - q.coeffs().squaredNorm());
  else
    q.normalize();
}

// 0 when every component of a, b, c is finite, else NaN or inf: a non-finite component
// survives the sums (inf + -inf is NaN) and 0 * (NaN or inf) is NaN. One sum of the three
// vectors (vectorised) instead of nine products. Always inlined: in the step loops compiled per
// contact model GCC called it, 15 instructions a particle and step (callgrind).
[[gnu::always_inline]] inline double nonfinite(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d s = a + b + c;
  return 0.0 * (s.x() + s.y() + s.z());
}

}  // namespace

System::StepConstants System::step_constants() const {
  const Params& p = params_;
  const int n = size();
  StepConstants c;
  c.n = n;
  c.threads = static_cast<std::size_t>(detail::n_threads(p, n));
  c.first_step = steps_;
  c.dt = p.dt;
  c.half_dt = 0.5 * p.dt;
  c.rebuild_distance2 = 0.25 * p.skin * p.skin;
  c.vdw = p.hamaker > 0.0;
  c.vdw_cutoff = p.vdw_cutoff;
  c.vdw_min_sep = p.vdw_min_sep;
  c.hamaker = p.hamaker;
  c.collision_log = p.collision_log;
  c.box_lo = p.box_lo;
  c.box_hi = p.box_hi;
  c.gravity = p.gravity;
  c.magnets = static_cast<int>(properties_.magnets.size());
  c.dipole_pairs = p.dipole_dipole && c.magnets > 1;
  c.field_on = field_.active();
  c.field_uniform = field_.uniform();
  c.rotate_all = p.rotate_all;
  c.floor_lanes = p.model == NormalModel::WaltonBraun && p.walton_gamma == 1.0 / 3.0 && !c.vdw;
  return c;
}

void System::prepare_run(const StepConstants& c) {
  const std::size_t nt = c.threads;
  if (scratch_.ended.size() < nt) scratch_.ended.resize(nt);
  if (scratch_.near.size() < nt) scratch_.near.resize(nt);
  if (scratch_.floor.size() < nt) scratch_.floor.resize(nt);
  if (scratch_.chunks.size() < 2 * nt) scratch_.chunks.resize(2 * nt);
  // the pruned lists: made again at the first step (the state may have changed since the last
  // run); a buffer of half the skin
  pruned_.buffer = 0.5 * params_.skin;
  ++pruned_.generation;
  pruned_.on = pairs_.i.size() >= 2 * static_cast<std::size_t>(c.n);
  pruned_.made.assign(nt, -1);
  pruned_.moved.assign(nt, {});
  if (pruned_.inner.size() < nt) pruned_.inner.resize(nt);
  pruned_.position.resize(static_cast<std::size_t>(c.n));
  scratch_.friction_ratio.assign(nt, 0.0);
  scratch_.first_nonfinite.assign(nt, c.n);
  scratch_.moved.assign(nt, 0);
  if (c.dipole_pairs) {  // positions and space-frame moments; the drift keeps them current
    const std::vector<int>& mag = properties_.magnets;
    if (dipoles_.size() != c.magnets) dipoles_.resize(c.magnets, params_.dipole_cutoff);
    for (int k = 0; k < c.magnets; ++k)
      dipoles_.set(k, particles_.position[mag[k]],
                   particles_.orientation[mag[k]] * particles_.body_dipole[mag[k]]);
    // a list between two neighbour builds: each magnet is within skin/2 of its position at the
    // last build and stays so until the next, so it moves by up to a skin from here
    if (dipoles_.needs_list()) dipoles_.build_list(2.0 * params_.skin);
  }
  pair_sums_.force.resize(static_cast<std::size_t>(c.n));
  pair_sums_.tangential.resize(static_cast<std::size_t>(c.n));
  pair_sums_.walled.assign(static_cast<std::size_t>(c.n), 0);
  pair_sums_.touched.assign(static_cast<std::size_t>(c.n), 0);
  const detail::ParticleState& ps = particles_;  // the run works on structure-of-arrays copies
  run_.position.load(ps.position);
  run_.velocity.load(ps.velocity);
  run_.omega.load(ps.omega);
  run_.force.load(ps.force);
  run_.torque.load(ps.torque);
  run_.position_at_build.load(ps.position_at_build);
  run_.orientation.load(ps.orientation);
}

// The state of the run back into the particle arrays.
void System::store_run_state() {
  detail::ParticleState& ps = particles_;
  run_.position.store(ps.position);
  run_.velocity.store(ps.velocity);
  run_.omega.store(ps.omega);
  run_.force.store(ps.force);
  run_.torque.store(ps.torque);
  run_.orientation.store(ps.orientation);
}

// First half kick and drift of particle i; flags a rebuild (locals: each array read and written
// once).
[[gnu::always_inline]] inline void System::drift(const StepConstants& c, int i, std::size_t tid) {
  detail::RunState& rs = run_;
  const detail::ParticleProperties& pp = properties_;
  const Eigen::Vector3d v = rs.velocity[i] + (c.half_dt * pp.inv_mass[i]) * rs.force[i];
  const Eigen::Vector3d w = rs.omega[i] + (c.half_dt * pp.inv_inertia[i]) * rs.torque[i];
  const Eigen::Vector3d x = rs.position[i] + c.dt * v;
  rs.velocity.set(i, v);
  rs.omega.set(i, w);
  rs.position.set(i, x);
  const int mi = pp.magnet_index[i];
  Eigen::Quaterniond q = rs.orientation[i];
  if (c.rotate_all || mi >= 0) {
    rotate(q, w, c.dt);
    rs.orientation.set(i, q);
  }
  if ((x - rs.position_at_build[i]).squaredNorm() > c.rebuild_distance2) scratch_.moved[tid] = 1;
  if (c.dipole_pairs && mi >= 0) dipoles_.set(mi, x, q * particles_.body_dipole[i]);
}

// Particle i's total force and torque at step stepno: pair sums, walls, gravity, magnet-magnet
// and external field; kick: the second half kick and the finiteness check.
template <class M>
[[gnu::always_inline]] inline void System::finish_particle(
    const StepConstants& c, int i, long stepno, double t, const Eigen::Vector3d& B_uniform,
    bool kick, std::size_t tid, std::vector<EndedContact>& ended, double& ratio) {
  detail::RunState& rs = run_;
  const detail::ParticleProperties& pp = properties_;
  Eigen::Vector3d F = pair_sums_.force_sum(i);
  const Eigen::Vector3d Tt = pair_sums_.tangential_sum(i);
  Eigen::Vector3d T = pp.radius[i] * Tt;  // tau = R n x F_t (both members, see contact.hpp)
  wall_forces<M>(c, i, stepno, t, ended, ratio, F, T);
  F += pp.mass[i] * c.gravity;
  const int mi = pp.magnet_index[i];
  if (mi >= 0) {
    if (c.dipole_pairs) {
      Eigen::Vector3d fd, td;
      dipoles_.sum(mi, fd, td);
      F += fd;
      T += td;
    }
    if (c.field_on) {
      const Eigen::Vector3d xi = rs.position[i];
      const Eigen::Vector3d m = rs.orientation[i] * particles_.body_dipole[i];
      T += m.cross(c.field_uniform ? B_uniform : field_.B(xi, t));  // thesis eq 4.16 / 4.20
      if (!c.field_uniform) F += field_.force(m, xi, t);            // thesis eq 4.19
    }
  }
  rs.force.set(i, F);
  rs.torque.set(i, T);
  if (kick) {
    const Eigen::Vector3d v = rs.velocity[i] + (c.half_dt * pp.inv_mass[i]) * F;
    const Eigen::Vector3d w = rs.omega[i] + (c.half_dt * pp.inv_inertia[i]) * T;
    rs.velocity.set(i, v);
    rs.omega.set(i, w);
    // a non-finite force or torque makes v or w non-finite in the kick
    const double z = nonfinite(rs.position[i], v, w);
    if (z != z) scratch_.first_nonfinite[tid] = std::min(scratch_.first_nonfinite[tid], i);
  }
}

// The vectorised particle loop needs the list's positions (the list is never stale inside a
// run).
inline bool System::plain_path(const StepConstants& c) const {
  return run_.position_at_build.x.size() == static_cast<std::size_t>(c.n);
}

// The wall history and collision record of particle i's first wall contact at the last step
// (the floor, for a resting particle): the near particles are scattered over the 6-slot arrays,
// which the hardware prefetcher does not follow.
inline void System::prefetch_wall(int i) const {
  const unsigned m = walls_.active_mask[i];
  if (m == 0) return;
  const std::size_t slot =
      6 * static_cast<std::size_t>(i) + static_cast<unsigned>(__builtin_ctz(m));
  const char* h = reinterpret_cast<const char*>(&walls_.history[slot]);
  __builtin_prefetch(h);
  __builtin_prefetch(h + sizeof(ContactHistory) - 1);
  if (walls_.log.size() > slot) {
    const char* l = reinterpret_cast<const char*>(&walls_.log[slot]);
    __builtin_prefetch(l);
    __builtin_prefetch(l + sizeof(ContactLog) - 1);
  }
}

// finish_particle and drift for the non-magnets [b, e), with the same bits: first, per particle
// near a wall, its wall forces added to its pair sums (walled: its torque is then complete), in
// the order of finish_particle (Walton–Braun contacts resting on the floor alone four at a time,
// floor_kernel.hpp); then the rest vectorised (gravity, kicks, drift, rotation).
template <class M>
void System::finish_plain(const StepConstants& c, int b, int e, long stepno, double t,
                          std::size_t tid, std::vector<EndedContact>& ended, double& ratio) {
  if (b >= e) return;  // (between two magnets)
  const detail::ParticleProperties& pp = properties_;
  detail::PairSums& sums = pair_sums_;
  detail::RunState& rs = run_;
  const detail::WallReach reach{rs.position.x.data(),
                                rs.position.y.data(),
                                rs.position.z.data(),
                                pp.radius.data(),
                                walls_.active_mask.data(),
                                {c.box_lo.x(), c.box_lo.y(), c.box_lo.z()},
                                {c.box_hi.x(), c.box_hi.y(), c.box_hi.z()},
                                c.vdw ? c.vdw_cutoff : 0.0};
  std::vector<int>& near = scratch_.near[tid];
  near.resize(static_cast<std::size_t>(c.n));
  const int nn = detail::near_walls(reach, b, e, sums.walled.data(), near.data());
  const auto walls_of = [&](int i) {  // walled: the torque is then complete
    Eigen::Vector3d F = sums.force_sum(i);
    Eigen::Vector3d T = pp.radius[i] * sums.tangential_sum(i);
    wall_contacts<M>(c, i, stepno, t, ended, ratio, F, T);
    sums.force.set(i, F);
    sums.tangential.set(i, T);
    sums.touched[i] = 1;
  };
  if (std::is_same_v<M, WaltonBraun> && c.floor_lanes) {
    // those resting on the floor alone four at a time, the rest one by one (each particle's
    // sums are its own, and the largest friction ratio is a maximum: the order is free)
    std::vector<detail::FloorEntry>& floor = scratch_.floor[tid];
    floor.clear();
    for (int k = 0; k < nn; ++k) {
      const int i = near[static_cast<std::size_t>(k)];
      double alpha;
      if (on_floor_only(c, i, alpha))
        floor.push_back({i, alpha, &pair_coeffs(particles_.species[i], -1)});
      else
        walls_of(i);
    }
    const detail::FloorContacts fc{floor.data(),
                                   static_cast<int>(floor.size()),
                                   detail::lanes(rs.velocity),
                                   detail::lanes(rs.omega),
                                   detail::lanes(sums.force),
                                   detail::lanes(sums.tangential),
                                   sums.touched.data(),
                                   pp.radius.data(),
                                   walls_.history.data(),
                                   c.collision_log ? walls_.log.data() : nullptr,
                                   c.dt,
                                   t + c.dt};
    for (std::size_t k = static_cast<std::size_t>(detail::floor_contacts(fc, ratio));
         k < floor.size(); ++k)
      walls_of(floor[k].i);
  } else {
    for (int k = 0; k < nn; ++k) {
      const int i = near[static_cast<std::size_t>(k)];
      if (k + 4 < nn) prefetch_wall(near[static_cast<std::size_t>(k + 4)]);
      walls_of(i);
    }
  }
  const detail::PlainParticles a{detail::lanes(sums.force),
                                 detail::lanes(sums.tangential),
                                 sums.touched.data(),
                                 sums.walled.data(),
                                 pp.radius.data(),
                                 pp.mass.data(),
                                 pp.inv_mass.data(),
                                 pp.inv_inertia.data(),
                                 detail::lanes(rs.position_at_build),
                                 detail::lanes(rs.position),
                                 detail::lanes(rs.velocity),
                                 detail::lanes(rs.omega),
                                 detail::lanes(rs.force),
                                 detail::lanes(rs.torque),
                                 {rs.orientation.x.data(), rs.orientation.y.data(),
                                  rs.orientation.z.data(), rs.orientation.w.data()},
                                 c.gravity.x(),
                                 c.gravity.y(),
                                 c.gravity.z(),
                                 c.dt,
                                 c.half_dt,
                                 c.rebuild_distance2,
                                 c.rotate_all,
                                 false};
  const detail::PlainResult r = detail::plain_particles(a, b, e);
  if (r.moved) scratch_.moved[tid] = 1;
  if (r.first_nonfinite < e)
    scratch_.first_nonfinite[tid] = std::min(scratch_.first_nonfinite[tid], r.first_nonfinite);
  if (r.large_rotation) {  // the kernel left these orientations: rotate's libm branch
    for (int i = b; i < e; ++i) {
      const Eigen::Vector3d w = rs.omega[i];
      const double wn2 = w.squaredNorm();
      if (!(wn2 > 0.0) || 0.25 * c.dt * c.dt * wn2 < detail::kRotationSeriesLimit) continue;
      Eigen::Quaterniond q = rs.orientation[i];
      rotate(q, w, c.dt);
      rs.orientation.set(i, q);
    }
  }
}

// The forces and torques of the non-magnets of thread tid's range at the step just computed,
// as finish_plain computed them (its vector loop does not store them): the pair sums and flags
// are still those of that step.
void System::store_plain_forces(const StepConstants& c, std::size_t tid) {
  const detail::ParticleProperties& pp = properties_;
  const detail::PairSums& sums = pair_sums_;
  for (int i = schedule_.range_begin[tid]; i < schedule_.range_begin[tid + 1]; ++i) {
    if (pp.magnet_index[i] >= 0) continue;
    const Eigen::Vector3d Tt = sums.tangential_sum(i);
    run_.force.set(i, sums.force_sum(i) + pp.mass[i] * c.gravity);
    run_.torque.set(i, sums.walled[i] ? Tt : Eigen::Vector3d(pp.radius[i] * Tt));
  }
}

// Forces at step stepno (time t) from the pair list; kick: finish the step (second half kick,
// finiteness check); fuse: then start the next step (first half kick, drift).
template <class M>
void System::force_phase(const StepConstants& c, long stepno, double t, bool kick, bool fuse,
                         std::size_t tid) {
  if (c.dipole_pairs) {  // the dipole pairs, row by row (rows shorten with a: dynamic)
#pragma omp for schedule(dynamic, 2) nowait
    for (int a = 0; a < c.magnets; ++a) dipoles_.row(a);
  }
  // a uniform field: once per step and thread
  const Eigen::Vector3d B_uniform = c.field_on && c.field_uniform
                                        ? field_.B(Eigen::Vector3d::Zero(), t)
                                        : Eigen::Vector3d::Zero();
  std::vector<EndedContact>& ended = scratch_.ended[tid];
  // a local copy, stored once at the end: the threads' values share a cache line, and the pair
  // kernel raises it at every chunk
  double ratio = scratch_.friction_ratio[tid];
  pair_forces<M>(stepno, t, ended, ratio, tid);
  // No barrier: the thread goes on with its own particles, whose pair sums are complete
  // (their cross terms were added after the barrier in pair_forces, and no other thread adds
  // to them), and whose drift no other thread reads any more (pairs across ranges were
  // evaluated before that barrier).
  scratch_.moved[tid] = 0;  // every thread read the flags before the barrier in pair_forces
  const int i0 = schedule_.range_begin[tid], i1 = schedule_.range_begin[tid + 1];
  if (kick && fuse && plain_path(c)) {
    // the magnets one by one, the runs of other particles between them vectorised, in
    // particle order (the order of the wall contacts that end)
    int b = i0;
    for (int m : properties_.magnets) {
      if (m < i0) continue;
      if (m >= i1) break;
      finish_plain<M>(c, b, m, stepno, t, tid, ended, ratio);
      finish_particle<M>(c, m, stepno, t, B_uniform, kick, tid, ended, ratio);
      drift(c, m, tid);
      b = m + 1;
    }
    finish_plain<M>(c, b, i1, stepno, t, tid, ended, ratio);
  } else {
    for (int i = i0; i < i1; ++i) {
      finish_particle<M>(c, i, stepno, t, B_uniform, kick, tid, ended, ratio);
      if (fuse) drift(c, i, tid);
    }
  }
  // stored only when raised: the line is shared, and a small system's step is a few us
  if (ratio != scratch_.friction_ratio[tid]) scratch_.friction_ratio[tid] = ratio;
  scratch_.busy[tid].busy += detail::now_seconds() - scratch_.busy[tid].start;
  ++scratch_.busy[tid].steps;
  barrier_.wait();
}

inline bool System::any_moved(const StepConstants& c) const {
  int m = 0;
  for (std::size_t k = 0; k < c.threads; ++k) m |= scratch_.moved[k];
  return m != 0;
}

inline int System::first_nonfinite(const StepConstants& c) const {
  int b = c.n;
  for (std::size_t k = 0; k < c.threads; ++k) b = std::min(b, scratch_.first_nonfinite[k]);
  return b;
}

void System::first_forces(int team) {
  if (moved_since_build()) build_neighbours();
  if (schedule_.threads != team) partition_pairs(team);
  forces_valid_ = true;
}

// One thread's part of advance: the forces of the current state when they are not valid (a
// new or loaded system), then the first drift, then per step the rebuild when a particle moved
// too far, the forces and the kick fused with the next drift. Every thread leaves the loop at
// the same step (the last one, or the first with a non-finite particle).
template <class M>
void System::step_loop(const StepConstants& c, long nsteps, bool init, int team, std::size_t tid,
                       long& done) {
  if (init) {
#pragma omp single
    first_forces(team);
    force_phase<M>(c, c.first_step, time_, false, false, tid);
  }
#pragma omp for schedule(static)
  for (int i = 0; i < c.n; ++i) drift(c, i, tid);
  for (long s = 0; s < nsteps; ++s) {
    const long stepno = c.first_step + s + 1;
    const double t = static_cast<double>(stepno) * c.dt;
    if (any_moved(c)) {
#pragma omp single
      {
        build_neighbours();
        partition_pairs(team);
      }
    } else if (team > 1 && params_.balance_interval > 0 && stepno % params_.balance_interval == 0) {
      // every thread takes this branch at the same step; the times are read in the single
#pragma omp single
      if (split_unbalanced()) partition_pairs(team);
    }
    const bool last = s + 1 == nsteps;
    force_phase<M>(c, stepno, t, true, !last, tid);
    if (first_nonfinite(c) < c.n || last) {
      // a run that stops at a non-finite state keeps that step's forces, as any run's end
      if (!last && plain_path(c)) store_plain_forces(c, tid);
#pragma omp single nowait
      done = s + 1;
      break;
    }
  }
}

void System::advance(long nsteps) {
  const StepConstants c = step_constants();
  prepare_run(c);
  const bool init = !forces_valid_;
  long done = 0;  // steps completed (written by one thread at the end)

  // Synchronisation: two barriers a step (after the pair forces; after the particle loop,
  // which finishes step s with the second half kick and starts step s+1 with the first half
  // kick and the drift). Flags (rebuild, non-finite) are per thread, written before a barrier and
  // read by every thread after it; ended contacts are kept per thread and merged once at the end.
  // The normal model is chosen here, once per run, for the whole region (step_loop<M>).
  const int nth = static_cast<int>(c.threads);
  int team = nth;  // the team OpenMP gives (fewer threads when nested, or limited)
  with_normal_model(params_.model, [&]<class M>(std::type_identity<M>) {
#pragma omp parallel num_threads(nth)
    {
#pragma omp single
      {
        team = detail::team_size();
        barrier_.reset(team);
        if (!init && schedule_.threads != team) partition_pairs(team);
      }
      step_loop<M>(c, nsteps, init, team, static_cast<std::size_t>(detail::thread_num()), done);
    }
  });
  finish_run(c, done);
}

// After the region: the clock, the collision log, the largest friction ratio, and the error for
// a non-finite particle.
void System::finish_run(const StepConstants& c, long done) {
  store_run_state();
  steps_ = c.first_step + done;
  time_ = static_cast<double>(steps_) * c.dt;
  merge_ended_contacts(c.threads);
  for (std::size_t k = 0; k < c.threads; ++k)
    max_friction_ratio_ = std::max(max_friction_ratio_, scratch_.friction_ratio[k]);
  const int bad = first_nonfinite(c);
  if (bad < c.n) {
    std::ostringstream os;
    os << "dem: non-finite state of particle " << bad << " (species '"
       << params_.species[particles_.species[bad]].name << "') at step " << steps_
       << " (t = " << time_ << " s)";
    throw std::runtime_error(os.str());
  }
}

}  // namespace maic::dem
