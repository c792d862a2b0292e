// The critical-velocity search of collision.hpp ("Critical velocity"): per equilibration seed,
// a bracket on the impact velocity, then a bisection; the seeds in parallel. A SeedSearch runs
// one seed's steps in order (lower v_low to a stick, raise v_high to a decided non-stick,
// bisect, record the bracket); critical_velocity() shares the thread budget and the first error
// between the seeds and averages their v_crit.
#include <algorithm>
#include <exception>
#include <stdexcept>

#include "engine/builder.hpp"
#include "engine/collision.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::md {

namespace {

void check_spec(const CriticalVelocitySpec& spec) {
  if (spec.seeds.empty()) throw std::invalid_argument("md: critical velocity needs a seed");
  if (!(spec.v_low_si > 0.0 && spec.v_high_si > spec.v_low_si))
    throw std::invalid_argument("md: need 0 < v_low < v_high");
  if (!(spec.rel_tol > 0.0 && spec.rel_tol < 1.0))
    throw std::invalid_argument("md: need 0 < rel_tol < 1");
}

// The particle shapes every seed equilibrates, and how the thread budget is split.
struct SearchPlan {
  ParticleShape s1, s2;
  int outer = 1;  // seeds run at once, one thread each when > 1
  MDParams md;    // md.threads: the threads of one run
};

// Seeds in parallel with one thread per run, or one seed at a time with all threads: a
// Simulation inside an active parallel region would get a team of one thread (nested
// parallelism is off) while splitting its work in md.threads chunks.
SearchPlan plan_search(const CriticalVelocitySpec& spec) {
  SearchPlan plan;
  const double a = fcc_equilibrium_lattice_constant(LJ(spec.md.cutoff, spec.md.shift));
  const int n2 = spec.molecules2 > 0 ? spec.molecules2 : spec.molecules;
  plan.s1 = build_fcc_sphere(spec.molecules, a, spec.angle1);
  plan.s2 = build_fcc_sphere(n2, a, spec.angle2);
#ifdef _OPENMP
  const int budget = spec.md.threads > 0 ? spec.md.threads : omp_get_max_threads();
#else
  const int budget = 1;
#endif
  plan.outer = std::max(1, std::min(static_cast<int>(spec.seeds.size()), budget));
  plan.md = spec.md;
  plan.md.threads = plan.outer > 1 ? 1 : budget;
  return plan;
}

// What the seeds running in parallel share: the first failure stops the others, and the run
// count feeds spec.on_run. Every access is an OpenMP atomic, except `reported` (thread 0 only).
struct SharedProgress {
  bool failed = false;
  int runs_done = 0;
  int reported = 0;
};

// Undecided is no evidence for either side (a run that neither stuck nor separated within its
// extensions); NoContact says nothing about sticking at all.
enum class Verdict { Sticks, NotSticking, Undecided, NoInfo };

// One seed's search; its bracket is [lo, hi], have_lo / have_hi once a decided run set the end.
class SeedSearch {
 public:
  SeedSearch(const CriticalVelocitySpec& spec, const SearchPlan& plan, SharedProgress& shared,
             CriticalVelocityEstimate& est)
      : spec_(spec), plan_(plan), shared_(shared), est_(est) {}

  void run() {
    equilibrate();
    lo_ = spec_.v_low_si;
    hi_ = spec_.v_high_si;
    lower_to_a_stick();
    if (have_lo_ && !have_hi_ && hi_ <= lo_) hi_ = 2.0 * lo_;
    raise_to_a_non_stick();
    est_.bracketed = have_lo_ && have_hi_;
    bisect();
    record_bracket();
  }

 private:
  // Particle 1 with the seed, particle 2 with seed + 0x9E3779B97F4A7C15 (collision.hpp).
  void equilibrate() {
    if (scripted()) return;
    EquilibrationParams e1 = spec_.eq, e2 = spec_.eq;
    e1.seed = est_.seed;
    e2.seed = est_.seed + 0x9E3779B97F4A7C15ull;
    p1_ = equilibrate_particle(plan_.s1, plan_.md, e1);
    p2_ = equilibrate_particle(plan_.s2, plan_.md, e2);
  }

  bool scripted() const { return static_cast<bool>(spec_.scripted_outcome); }
  bool room() const { return static_cast<int>(est_.runs.size()) < spec_.max_runs; }

  // The first run at v_low; while it does not stick, v_low is halved (a decided non-stick
  // becomes the upper end).
  void lower_to_a_stick() {
    for (int t = 0; t < 7 && !have_lo_ && !est_.no_contact && room(); ++t) {
      const Verdict r = run_at(lo_);
      if (r == Verdict::Sticks)
        have_lo_ = true;
      else if (r == Verdict::NotSticking)
        hi_ = lo_, have_hi_ = true, lo_ *= 0.5;
      else if (r == Verdict::Undecided)
        lo_ *= 0.5;  // not an upper end: look for a decided run below
      else
        est_.no_contact = true;  // slower would not touch either
    }
  }

  // Once a run sticks and no upper end is known, v_high is tried and doubled.
  void raise_to_a_non_stick() {
    for (int t = 0; t < 7 && have_lo_ && !have_hi_ && !est_.no_contact && room(); ++t) {
      const Verdict r = run_at(hi_);
      if (r == Verdict::NotSticking)
        have_hi_ = true;
      else if (r == Verdict::Sticks)
        lo_ = hi_, hi_ *= 2.0;
      else if (r == Verdict::Undecided)
        hi_ *= 2.0;  // not an upper end: the sticking end stays, look faster
      else
        est_.no_contact = true;
    }
  }

  void bisect() {
    while (est_.bracketed && !est_.no_contact && !est_.stopped_undecided &&
           (hi_ - lo_) / hi_ > spec_.rel_tol && room()) {
      const double mid = 0.5 * (lo_ + hi_);
      const Verdict r = run_at(mid);
      if (r == Verdict::NoInfo)
        est_.no_contact = true;
      else if (r == Verdict::Undecided)
        est_.stopped_undecided = true;  // neither end can move: the bracket stays open inside
      else
        (r == Verdict::Sticks ? lo_ : hi_) = mid;
    }
  }

  // Bracketed: v_crit is the midpoint. Otherwise what is known, for the error message: the
  // fastest stick and the slowest decided non-stick seen (0 if none).
  void record_bracket() {
    if (!est_.bracketed) {
      for (const auto& [v, o] : est_.runs) {
        if (o == Outcome::Stick) est_.v_stick_si = std::max(est_.v_stick_si, v);
        if (o == Outcome::Bounce || o == Outcome::Pass || o == Outcome::Fragment)
          est_.v_nonstick_si = est_.v_nonstick_si > 0.0 ? std::min(est_.v_nonstick_si, v) : v;
      }
      return;
    }
    est_.v_stick_si = lo_;
    est_.v_nonstick_si = hi_;
    est_.v_crit_si = 0.5 * (lo_ + hi_);
  }

  // One collision at v_si [m/s] (or the scripted outcome), recorded in the seed's runs.
  Verdict run_at(double v_si) {
    bool halt = false;
#pragma omp atomic read
    halt = shared_.failed;
    if (halt) throw std::runtime_error("md: stopped");  // another seed failed
    PairPlacement pl;
    pl.gap = spec_.gap;
    pl.offset_fraction = spec_.offset_fraction;
    pl.impact_velocity = spec_.units.to_reduced(v_si, Units::Kind::Velocity);
    const Outcome o =
        scripted() ? spec_.scripted_outcome(v_si, est_.seed)
                   : run_collision(place_pair(p1_, p2_, pl), plan_.md, spec_.collision).outcome;
    est_.runs.emplace_back(v_si, o);
    count_run();
    switch (o) {
      case Outcome::Stick:
        return Verdict::Sticks;
      case Outcome::NoContact:
        return Verdict::NoInfo;
      case Outcome::Undecided:
        ++est_.undecided;
        return Verdict::Undecided;
      default:
        return Verdict::NotSticking;
    }
  }

  // spec.on_run is called on the calling thread only (OpenMP thread 0), never concurrently.
  void count_run() {
#pragma omp atomic
    ++shared_.runs_done;
#ifdef _OPENMP
    if (spec_.on_run && omp_get_thread_num() == 0) {
#else
    if (spec_.on_run) {
#endif
      int done = 0;
#pragma omp atomic read
      done = shared_.runs_done;
      if (done != shared_.reported) spec_.on_run(shared_.reported = done);
    }
  }

  const CriticalVelocitySpec& spec_;
  const SearchPlan& plan_;
  SharedProgress& shared_;
  CriticalVelocityEstimate& est_;
  Particle p1_, p2_;
  double lo_ = 0.0, hi_ = 0.0;  // [m/s]
  bool have_lo_ = false, have_hi_ = false;
};

// The runs of all seeds, and the mean, min and max v_crit over the bracketed ones.
void summarise_seeds(CriticalVelocityResult& res) {
  double sum = 0.0;
  int cnt = 0;
  res.min_si = 1e300;
  res.max_si = 0.0;
  for (const auto& e : res.per_seed) {
    res.runs += static_cast<int>(e.runs.size());
    if (e.bracketed) {
      sum += e.v_crit_si;
      ++cnt;
      res.min_si = std::min(res.min_si, e.v_crit_si);
      res.max_si = std::max(res.max_si, e.v_crit_si);
    }
  }
  res.bracketed = cnt;
  res.mean_si = cnt ? sum / cnt : 0.0;
  if (!cnt) res.min_si = 0.0;
}

}  // namespace

CriticalVelocityResult critical_velocity(const CriticalVelocitySpec& spec) {
  check_spec(spec);
  const SearchPlan plan = plan_search(spec);
  const int nseeds = static_cast<int>(spec.seeds.size());
  CriticalVelocityResult res;
  res.per_seed.resize(nseeds);
  res.diameter_si = spec.units.to_si(plan.s1.diameter, Units::Kind::Length);
  res.diameter2_si = spec.units.to_si(plan.s2.diameter, Units::Kind::Length);
  SharedProgress shared;
  std::exception_ptr error;
#pragma omp parallel for num_threads(plan.outer) schedule(dynamic, 1)
  for (int k = 0; k < nseeds; ++k) {
    bool stop = false;
#pragma omp atomic read
    stop = shared.failed;
    if (stop) continue;
    try {
      CriticalVelocityEstimate& est = res.per_seed[k];
      est.seed = spec.seeds[k];
      SeedSearch(spec, plan, shared, est).run();
    } catch (...) {
#pragma omp critical(maic_md_cv_error)
      if (!error) error = std::current_exception();
#pragma omp atomic write
      shared.failed = true;
    }
  }
  if (error) std::rethrow_exception(error);
  summarise_seeds(res);
  return res;
}

}  // namespace maic::md
