#include "engine/collision.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace maic::md {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Stick:
      return "stick";
    case Outcome::Bounce:
      return "bounce";
    case Outcome::Pass:
      return "pass";
    case Outcome::Fragment:
      return "fragment";
    case Outcome::Undecided:
      return "undecided";
    case Outcome::NoContact:
      return "no_contact";
  }
  return "?";
}

PairSystem place_pair(const Particle& p1, const Particle& p2, const PairPlacement& pl) {
  PairSystem s;
  s.n1 = p1.size();
  s.d1 = p1.diameter;
  s.d2 = p2.diameter;
  s.impact_velocity = pl.impact_velocity;
  const double dx = 0.5 * (s.d1 + s.d2) + pl.gap;
  const double b = pl.offset_fraction * 0.5 * (s.d1 + s.d2);
  const auto add = [&](const Particle& p, double sx, double sy, double vx) {
    for (int i = 0; i < p.size(); ++i) {
      s.pos.insert(s.pos.end(), {p.pos[3 * i] + sx, p.pos[3 * i + 1] + sy, p.pos[3 * i + 2]});
      s.vel.insert(s.vel.end(), {p.vel[3 * i] + vx, p.vel[3 * i + 1], p.vel[3 * i + 2]});
    }
  };
  add(p1, -0.5 * dx, -0.5 * b, 0.5 * pl.impact_velocity);
  add(p2, 0.5 * dx, 0.5 * b, -0.5 * pl.impact_velocity);
  // Overlap check with a 0.8 sigma cell list (O(N)).
  NeighborList nl;
  nl.build(s.pos.data(), s.size(), Box{}, 0.8, 1);
  if (nl.pair_count() > 0) {
    const auto& c = nl.chunks()[0];
    int i = 0;
    while (c.start[i + 1] == 0) ++i;
    const int j = static_cast<int>(c.nbr[0] & NeighborList::kIndexMask);
    std::ostringstream m;
    m << "md: overlapping placement: atoms " << i << " and " << j
      << " are closer than 0.8 sigma (gap " << pl.gap << " sigma, offset " << pl.offset_fraction
      << " D); increase the gap";
    throw std::invalid_argument(m.str());
  }
  return s;
}

namespace {

// The atoms of particle 2 in the order of coordinate k (0: x, 1: y), and those coordinates: the
// two scans below walk outwards from each atom of particle 1 and stop where that coordinate
// alone rules the rest out, instead of trying every pair (2 x 10^10 of them for two particles of
// 10^5 molecules). They skip only pairs that cannot change the result, and compute every pair
// they keep as the full double loop did, so the results are the same bits.
struct SortedAlong {
  std::vector<int> atom;
  std::vector<double> coord;
  SortedAlong(const PairSystem& s, int k) {
    atom.resize(static_cast<std::size_t>(s.size() - s.n1));
    std::iota(atom.begin(), atom.end(), s.n1);
    std::sort(atom.begin(), atom.end(),
              [&](int a, int b) { return s.pos[3 * a + k] < s.pos[3 * b + k]; });
    for (int j : atom) coord.push_back(s.pos[3 * j + k]);
  }
  // Calls f(j) for the atoms j going down and then up from coordinate c, while keep(c_j - c).
  template <class Keep, class F>
  void outwards(double c, Keep&& keep, F&& f) const {
    const auto mid =
        static_cast<std::size_t>(std::lower_bound(coord.begin(), coord.end(), c) - coord.begin());
    for (std::size_t k = mid; k-- > 0 && keep(coord[k] - c);) f(atom[k]);
    for (std::size_t k = mid; k < atom.size() && keep(coord[k] - c); ++k) f(atom[k]);
  }
};

}  // namespace

double closest_distance(const PairSystem& s) {
  double d2 = 1e300;
  const double* x = s.pos.data();
  const SortedAlong along_x(s, 0);
  for (int i = 0; i < s.n1; ++i)
    // |x_i - x_j|^2 <= the full squared distance: once it reaches d2, no atom further out is
    // closer
    along_x.outwards(
        x[3 * i], [&](double dx) { return dx * dx < d2; },
        [&](int j) {
          const double a = x[3 * i] - x[3 * j], b = x[3 * i + 1] - x[3 * j + 1],
                       c = x[3 * i + 2] - x[3 * j + 2];
          d2 = std::min(d2, a * a + b * b + c * c);
        });
  return std::sqrt(d2);
}

double first_contact_time(const PairSystem& s, double contact_distance) {
  const double v = s.impact_velocity, d2 = contact_distance * contact_distance;
  const double* x = s.pos.data();
  double best = std::numeric_limits<double>::infinity();
  const SortedAlong along_y(s, 1);
  for (int i = 0; i < s.n1; ++i) {
    bool touching = false;
    // a pair with Y^2 > d2 has rho2 > d2: never within d, not touching (skipped as before)
    along_y.outwards(
        x[3 * i + 1], [&](double dy) { return dy * dy <= d2; },
        [&](int j) {
          const double X = x[3 * j] - x[3 * i], Y = x[3 * j + 1] - x[3 * i + 1],
                       Z = x[3 * j + 2] - x[3 * i + 2];
          const double rho2 = Y * Y + Z * Z;
          if (X * X + rho2 <= d2) touching = true;
          if (!(v > 0.0) || rho2 > d2 || X <= 0.0) return;  // never within d, or moving apart
          best = std::min(best, (X - std::sqrt(d2 - rho2)) / v);
        });
    if (touching) return 0.0;
  }
  return best;
}

double gap_for_closest_distance(const Particle& p1, const Particle& p2, const PairPlacement& pl,
                                double closest) {
  if (!(closest >= 0.8)) {
    std::ostringstream m;
    m << "md: closest-atom distance " << closest
      << " sigma is below the 0.8 sigma overlap limit of the placement";
    throw std::invalid_argument(m.str());
  }
  PairPlacement q = pl;
  q.gap = closest - 1.0;  // start: the sphere gap if the surfaces touched the D/2 spheres
  double err = 0.0;
  for (int it = 0; it < 200; ++it) {
    // Without the overlap check: intermediate gaps may put atoms too close.
    PairSystem s;
    s.n1 = p1.size();
    const double dx = 0.5 * (p1.diameter + p2.diameter) + q.gap;
    const double b = q.offset_fraction * 0.5 * (p1.diameter + p2.diameter);
    const auto add = [&s](const Particle& p, double sx, double sy) {
      for (int i = 0; i < p.size(); ++i)
        s.pos.insert(s.pos.end(), {p.pos[3 * i] + sx, p.pos[3 * i + 1] + sy, p.pos[3 * i + 2]});
    };
    add(p1, -0.5 * dx, -0.5 * b);
    add(p2, 0.5 * dx, 0.5 * b);
    err = closest - closest_distance(s);
    if (std::abs(err) <= 1e-12) return q.gap;
    q.gap += err;
  }
  std::ostringstream m;
  m << "md: no sphere gap found for a closest-atom distance of " << closest << " sigma (residual "
    << err << " sigma after 200 iterations)";
  throw std::runtime_error(m.str());
}

Observation to_si(const Observation& o, const Units& u) {
  using K = Units::Kind;
  Observation r = o;
  r.time = u.to_si(o.time, K::Time);
  for (int d = 0; d < 3; ++d) {
    r.sep[d] = u.to_si(o.sep[d], K::Length);
    r.vrel[d] = u.to_si(o.vrel[d], K::Velocity);
    r.force12[d] = u.to_si(o.force12[d], K::Force);
  }
  r.distance = u.to_si(o.distance, K::Length);
  r.neck_diameter = u.to_si(o.neck_diameter, K::Length);
  for (int p = 0; p < 2; ++p) r.temperature[p] = u.to_si(o.temperature[p], K::Temperature);
  r.potential = u.to_si(o.potential, K::Energy);
  r.kinetic = u.to_si(o.kinetic, K::Energy);
  r.total = u.to_si(o.total, K::Energy);
  return r;
}

namespace {

int find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The centre-of-mass motion of the two particles, their temperatures and the energies.
void observe_particles(const Simulation& sim, int n1, Observation& o) {
  const int n = sim.size();
  const auto& x = sim.positions();
  const auto& v = sim.velocities();
  double c1[3], c2[3], v1[3], v2[3];
  center_of_mass(x, 0, n1, c1);
  center_of_mass(x, n1, n, c2);
  center_of_mass(v, 0, n1, v1);
  center_of_mass(v, n1, n, v2);
  for (int d = 0; d < 3; ++d) {
    o.sep[d] = c2[d] - c1[d];
    o.vrel[d] = v2[d] - v1[d];
  }
  o.distance = std::sqrt(o.sep[0] * o.sep[0] + o.sep[1] * o.sep[1] + o.sep[2] * o.sep[2]);
  o.temperature[0] = n1 > 1 ? 2.0 * internal_kinetic_energy(v, 0, n1) / (3.0 * n1 - 3.0) : 0.0;
  o.temperature[1] =
      n - n1 > 1 ? 2.0 * internal_kinetic_energy(v, n1, n) / (3.0 * (n - n1) - 3.0) : 0.0;
  o.potential = sim.potential_energy();
  o.kinetic = sim.kinetic_energy();
  o.total = o.potential + o.kinetic;
}

// Per atom: bonds (within 1.5 sigma) to its own and to the other particle, whether any atom is
// within rc, whether it touches the other particle; and the 1.5 sigma graph's components.
struct BondGraph {
  std::vector<int> same, other, parent;
  std::vector<char> has_rc, contact;
  explicit BondGraph(int n) : same(n, 0), other(n, 0), parent(n), has_rc(n, 0), contact(n, 0) {
    std::iota(parent.begin(), parent.end(), 0);
  }
};

// One pass over the Verlet pairs (they contain every pair within rc): the bond graph, and the
// force on particle 1 from particle 2 into o.force12.
void observe_pairs(const Simulation& sim, int n1, BondGraph& g, Observation& o) {
  constexpr double kBond2 = 1.5 * 1.5;
  const auto& x = sim.positions();
  const double rc2 = sim.lj().rc2;
  // the cross pairs' force as the integrator sees it (core.hpp, "Cross interaction")
  const double e12 = sim.params().split == n1 ? sim.params().epsilon_12 : 1.0;
  sim.for_each_pair([&](int i, int j, const double* sh) {
    const double d[3] = {x[3 * i] - x[3 * j] - sh[0], x[3 * i + 1] - x[3 * j + 1] - sh[1],
                         x[3 * i + 2] - x[3 * j + 2] - sh[2]};
    const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (r2 >= rc2) return;
    g.has_rc[i] = g.has_rc[j] = 1;
    const bool cross = (i < n1) != (j < n1);
    if (cross) {
      const double sr2 = 1.0 / r2, sr6 = sr2 * sr2 * sr2;
      const double fr = e12 * 24.0 * sr6 * (2.0 * sr6 - 1.0) * sr2;
      const double sign = i < n1 ? 1.0 : -1.0;  // force on the particle-1 atom
      for (int q = 0; q < 3; ++q) o.force12[q] += sign * fr * d[q];
    }
    if (r2 >= kBond2) return;
    if (cross) {
      ++g.other[i], ++g.other[j];
      g.contact[i] = g.contact[j] = 1;
    } else {
      ++g.same[i], ++g.same[j];
    }
    const int a = find(g.parent, i), b = find(g.parent, j);
    if (a != b) g.parent[std::max(a, b)] = std::min(a, b);
  });
}

// Exchanged and evaporated atoms, the main clusters, whether they are one, and the lost atoms.
void observe_clusters(int n, int n1, BondGraph& g, Observation& o) {
  for (int i = 0; i < n; ++i) {
    if (g.other[i] > g.same[i]) ++o.exchanged;
    if (!g.has_rc[i]) ++o.evaporated;
  }
  std::vector<int> count1(n, 0), count2(n, 0);
  for (int i = 0; i < n; ++i) ++(i < n1 ? count1 : count2)[find(g.parent, i)];
  const int m1 = static_cast<int>(std::max_element(count1.begin(), count1.end()) - count1.begin());
  const int m2 = static_cast<int>(std::max_element(count2.begin(), count2.end()) - count2.begin());
  o.connected = m1 == m2;
  for (int i = 0; i < n; ++i) {
    const int r = find(g.parent, i);
    if (r != m1 && r != m2 && g.has_rc[i]) ++o.lost[i < n1 ? 0 : 1];
  }
}

// The neck: twice the largest distance of a contact atom from the axis through the contact
// atoms' centroid along the COM separation (0 without contact atoms).
double neck_diameter(const std::vector<double>& x, const BondGraph& g, const Observation& o) {
  const int n = static_cast<int>(g.contact.size());
  double cs[3] = {0, 0, 0};
  int ns = 0;
  for (int i = 0; i < n; ++i)
    if (g.contact[i]) {
      for (int d = 0; d < 3; ++d) cs[d] += x[3 * i + d];
      ++ns;
    }
  if (!(ns > 0 && o.distance > 0.0)) return 0.0;
  const double u[3] = {o.sep[0] / o.distance, o.sep[1] / o.distance, o.sep[2] / o.distance};
  for (double& c : cs) c /= ns;
  double rmax2 = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!g.contact[i]) continue;
    const double r[3] = {x[3 * i] - cs[0], x[3 * i + 1] - cs[1], x[3 * i + 2] - cs[2]};
    const double along = r[0] * u[0] + r[1] * u[1] + r[2] * u[2];
    const double p2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - along * along;
    rmax2 = std::max(rmax2, p2);
  }
  return 2.0 * std::sqrt(rmax2);
}

}  // namespace

Observation observe(const Simulation& sim, int n1) {
  Observation o;
  o.step = sim.steps_done();
  o.time = o.step * sim.params().dt;
  observe_particles(sim, n1, o);
  BondGraph g(sim.size());
  observe_pairs(sim, n1, g, o);
  observe_clusters(sim.size(), n1, g, o);
  o.neck_diameter = neck_diameter(sim.positions(), g, o);
  return o;
}

Outcome classify(const std::vector<Observation>& obs, const PairSystem& sys,
                 const CollisionParams& cp, std::string* reason) {
  std::ostringstream why;
  Outcome out = Outcome::Undecided;
  if (obs.empty()) {
    if (reason) *reason = "no observations";
    return out;
  }
  const Observation& last = obs.back();
  const int n2 = sys.size() - sys.n1;
  const double f1 = double(last.lost[0]) / std::max(1, sys.n1);
  const double f2 = double(last.lost[1]) / std::max(1, n2);
  std::size_t w0 = obs.size() - 1;
  while (w0 > 0 && obs[w0 - 1].step >= last.step - cp.window_steps) --w0;
  const Observation& first = obs[w0];
  bool all = true, none = true;
  for (std::size_t k = w0; k < obs.size(); ++k) {
    all = all && obs[k].connected;
    none = none && !obs[k].connected;
  }
  const double dc = 0.5 * (sys.d1 + sys.d2) + cp.contact_margin;
  const double span = last.time - first.time;
  const double rate = span > 0.0 ? (last.distance - first.distance) / span : 0.0;
  why << "window " << first.step << "-" << last.step << ": |s| " << last.distance << " (d_c " << dc
      << "), d|s|/dt " << rate << ", u_x " << last.vrel[0] << ", connected "
      << (all    ? "always"
          : none ? "never"
                 : "sometimes")
      << ", lost " << last.lost[0] << "+" << last.lost[1] << ", evaporated " << last.evaporated;
  if (f1 > cp.fragment_fraction || f2 > cp.fragment_fraction)
    out = Outcome::Fragment;
  else if (all && last.distance < dc && std::abs(rate) < cp.sep_rate_tol)
    out = Outcome::Stick;
  else if (none && last.distance > dc && rate > 0.0)
    out = last.vrel[0] > 0.0 ? Outcome::Bounce : Outcome::Pass;
  else if (rate <= 0.0 &&
           std::none_of(obs.begin(), obs.end(), [](const Observation& o) { return o.connected; }))
    out = Outcome::NoContact;
  if (reason) *reason = why.str();
  return out;
}

namespace {

void write_xyz(std::ofstream& f, const Simulation& sim, int n1, const Units& u) {
  const double ang = u.sigma * 1e10, ps = u.time() * 1e12;
  const auto& x = sim.positions();
  f << sim.size() << "\n"
    << "Properties=species:S:1:pos:R:3:particle:I:1 Time="
    << sim.steps_done() * sim.params().dt * ps << " Step=" << sim.steps_done()
    << " units=Angstrom,ps pbc=\"F F F\"\n";
  for (int i = 0; i < sim.size(); ++i)
    f << "Ar " << x[3 * i] * ang << " " << x[3 * i + 1] * ang << " " << x[3 * i + 2] * ang << " "
      << (i < n1 ? 1 : 2) << "\n";
}

}  // namespace

long approach_steps(const PairSystem& sys, const MDParams& md, const CollisionParams& cp,
                    bool* capped) {
  double t = first_contact_time(sys, cp.contact_distance);
  if (!std::isfinite(t) && sys.impact_velocity > 0.0) {
    // rigid paths never meet (offset): until the centres are level along x
    double c1[3], c2[3];
    center_of_mass(sys.pos, 0, sys.n1, c1);
    center_of_mass(sys.pos, sys.n1, sys.size(), c2);
    t = std::max(0.0, c2[0] - c1[0]) / sys.impact_velocity;
  }
  if (!std::isfinite(t)) t = 0.0;  // at rest apart: only the attraction can bring them together
  const double steps = std::ceil(t / md.dt);
  const bool cut = steps > static_cast<double>(cp.max_approach_steps);
  if (capped) *capped = cut;
  return cut ? cp.max_approach_steps : static_cast<long>(steps);
}

CollisionResult run_collision(const PairSystem& sys, const MDParams& md,
                              const CollisionParams& cp) {
  if (md.box.periodic) throw std::invalid_argument("md: collisions run in open space");
  MDParams pair_md = md;
  pair_md.split = sys.n1;  // epsilon_12 acts between the two particles
  Simulation sim(sys.pos, sys.vel, pair_md);
  CollisionResult res;
  std::ofstream xyz;
  if (!cp.xyz_path.empty() && cp.xyz_interval > 0) {
    xyz.open(cp.xyz_path);
    if (!xyz) throw std::runtime_error("md: cannot write " + cp.xyz_path);
  }
  const int every = std::max(1, cp.observe_interval);
  const double e0 = sim.potential_energy() + sim.kinetic_energy();
  double e_block = e0;
  const auto record = [&] {
    res.observations.push_back(observe(sim, sys.n1));
    if (xyz.is_open() && sim.steps_done() % cp.xyz_interval == 0)
      write_xyz(xyz, sim, sys.n1, cp.units);
  };
  const auto advance = [&](long nsteps) {
    for (long s = 0; s < nsteps; ++s) {
      sim.step(md.dt);
      const long k = sim.steps_done();
      if (k % 1000 == 0) {
        const double e = sim.potential_energy() + sim.kinetic_energy();
        const double drift = std::abs(e - e_block) / std::max(std::abs(e0), 1e-12);
        if (drift > cp.drift_limit) {
          std::ostringstream m;
          m << "md: NVE energy drift |dE/E0| = " << drift << " over the 1000 steps ending at step "
            << k << " exceeds " << cp.drift_limit
            << "; try a time step half as large (dt = " << 0.5 * md.dt << " tau)";
          throw std::runtime_error(m.str());
        }
        e_block = e;
        if (cp.on_block) cp.on_block(k);
      }
      if (k % every == 0 || (xyz.is_open() && k % cp.xyz_interval == 0)) record();
    }
  };
  res.approach_steps = approach_steps(sys, md, cp, &res.approach_capped);
  record();
  advance(res.approach_steps + cp.steps);
  res.outcome = classify(res.observations, sys, cp, &res.reason);
  while ((res.outcome == Outcome::Undecided || res.outcome == Outcome::NoContact) &&
         res.extensions < cp.max_extensions) {
    advance(cp.extension_steps);
    ++res.extensions;
    res.outcome = classify(res.observations, sys, cp, &res.reason);
  }
  // keep only the regular samples (XYZ-only samples were also recorded)
  std::erase_if(res.observations, [&](const Observation& o) { return o.step % every != 0; });
  res.steps = sim.steps_done();
  res.list_builds = sim.list_builds();
  return res;
}

}  // namespace maic::md
