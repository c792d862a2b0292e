// Contact laws of the DEM engine: restitution, energy conservation, friction limit, sliding ->
// rolling, collision-log values. Expected values are derived analytically in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/system.hpp"

using namespace maic::dem;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

Species host(double kn = 1e3, double e = 0.8, double mu = 0.5) {
  Species s;
  s.name = "host";
  s.radius = 1e-3;
  s.density = 1000.0;
  s.material.kn = kn;
  s.material.restitution = e;
  s.material.friction = mu;
  return s;
}

double mass(const Species& s) {
  return 4.0 / 3.0 * kPi * std::pow(s.radius, 3) * s.density;
}

Params base(const Species& s, NormalModel model) {
  Params p;
  p.species = {s};
  p.wall = s.material;
  p.model = model;
  p.gravity = Vector3d::Zero();
  p.box_lo = Vector3d(-0.02, -0.02, -0.02);
  p.box_hi = Vector3d(0.02, 0.02, 0.02);
  p.skin = 2e-4;
  return p;
}

// Two spheres approaching along x at relative speed v; returns the relative velocity after.
double head_on(System& sys, double v, double* duration = nullptr) {
  const double r = sys.params().species[0].radius;
  sys.insert({{0, Vector3d(-r - 1e-5, 0, 0), Vector3d(0.5 * v, 0, 0)},
              {0, Vector3d(r + 1e-5, 0, 0), Vector3d(-0.5 * v, 0, 0)}});
  const double t_gap = 2e-5 / v;
  sys.run(static_cast<long>(t_gap / sys.params().dt) + 10);
  long n = 0;
  while ((sys.position(1) - sys.position(0)).norm() < 2 * r + 1e-12 && n < 10000000) {
    sys.step();
    ++n;
  }
  if (duration) *duration = n * sys.params().dt;
  sys.run(10);
  return (sys.velocity(1) - sys.velocity(0)).x();
}

}  // namespace

TEST(DemContact, WaltonBraunRestitutionIsSqrtK1OverK2) {
  for (double e : {0.5, 0.8, 0.95}) {
    Params p = base(host(1e3, e), NormalModel::WaltonBraun);
    const double mstar = 0.5 * mass(p.species[0]);
    p.dt = kPi * std::sqrt(mstar / 1e3) / 200.0;
    System sys(p);
    const double c = sys.pair_coeffs(0, 0).k1 / sys.pair_coeffs(0, 0).k2;
    EXPECT_NEAR(std::sqrt(c), e, 1e-12);
    const double vout = head_on(sys, 0.2);
    EXPECT_NEAR(vout / 0.2, e, 0.01 * e) << "e = " << e;
  }
}

TEST(DemContact, HertzDampingExactGivesChosenRestitution) {
  // the dimensionless ODE: c = 0 is elastic; energy v^2/2 = (2/5) x^{5/2} gives
  // x_m = (5/4)^{2/5} and duration 2 x_m int_0^1 du/sqrt(1 - u^{5/2})
  //   = 2 x_m sqrt(pi) Gamma(7/5)/Gamma(9/10) = 3.2182 (i.e. 2.943 (5/4)^{2/5}, Hertz 1882)
  double tau = 0;
  EXPECT_NEAR(hertz_restitution_from_c(0.0, &tau), 1.0, 1e-6);
  const double tau_exact =
      2 * std::pow(1.25, 0.4) * std::sqrt(kPi) * std::tgamma(1.4) / std::tgamma(0.9);
  EXPECT_NEAR(tau, tau_exact, 1e-4);
  for (double e : {0.5, 0.8}) {
    Species s = host();
    s.material.restitution = e;
    Params p = base(s, NormalModel::HertzMindlin);
    p.dt = 2e-7;
    System sys(p);
    for (double v : {0.05, 0.5}) {
      System a(p);
      const double vout = head_on(a, v);
      EXPECT_NEAR(vout / v, e, 0.01 * e) << "e = " << e << " v = " << v;
    }
  }
}

TEST(DemContact, HertzLiggghtsDampingGivesTheNominalRestitution) {
  // The LIGGGHTS closed form, derived for a linear spring, gives the Hertz law with this damping
  // form (gamma ~ alpha^(1/4)) the same restitution as the exact c(e): the ODE's e for it is the
  // nominal one to < 1e-5 (issue 14's comparison with LIGGGHTS 3.8: 5e-7), and the engine
  // reproduces it.
  Params p = base(host(), NormalModel::HertzMindlin);
  p.damping = HertzDamping::Liggghts;
  p.dt = 2e-7;
  System sys(p);
  const double e_pred = hertz_restitution_from_c(hertz_c_liggghts(0.8));
  EXPECT_NEAR(e_pred, 0.8, 1e-5);
  EXPECT_NEAR(hertz_c_liggghts(0.8), hertz_c_exact(0.8), 1e-4 * hertz_c_exact(0.8));
  const double vout = head_on(sys, 0.3);
  EXPECT_NEAR(vout / 0.3, e_pred, 0.01);
  RecordProperty("liggghts_e_for_nominal_0p8", std::to_string(e_pred));
}

TEST(DemContact, CollisionLogSingleHeadOn) {
  // Walton–Braun, m* = m/2: loading m* v^2/2 = K1 a_m^2/2 => a_m = v sqrt(m*/K1), F_max = K1 a_m.
  // Logged duration = the time of non-zero force: loading quarter period (pi/2) sqrt(m*/K1),
  // unloading quarter period (pi/2) sqrt(m*/K2) down to alpha0 = a_m (1 - e^2), where the force
  // is zero; the free flight through the dent at e v after it, sqrt(m*/K1) (1 - e^2)/e, is not
  // counted: T = (pi/2) sqrt(m*/K1) (1 + e).
  const double e = 0.8, k1 = 1e3, v = 0.2;
  Params p = base(host(k1, e, 0.5), NormalModel::WaltonBraun);
  const double ms = 0.5 * mass(p.species[0]);
  const double w = std::sqrt(ms / k1);
  p.dt = kPi * w / 400.0;
  System sys(p);
  head_on(sys, v);
  ASSERT_EQ(sys.collisions().size(), 1u);
  const CollisionRecord& r = sys.collisions()[0];
  EXPECT_EQ(r.pair_type, "host-host");
  EXPECT_EQ(r.i, 0);
  EXPECT_EQ(r.j, 1);
  EXPECT_NEAR(r.normal_velocity, v, 1e-9);
  EXPECT_NEAR(r.max_overlap, v * w, 1e-3 * v * w);
  EXPECT_NEAR(r.max_normal_force, k1 * v * w, 1e-3 * k1 * v * w);
  const double T = 0.5 * kPi * w * (1 + e);
  EXPECT_NEAR(r.duration, T, 2.0 * p.dt);
  EXPECT_NEAR(r.rebound_velocity, e * v, 0.01 * e * v);
  EXPECT_NEAR(r.reduced_mass, ms, 1e-15);
  EXPECT_NEAR(r.effective_radius, 0.5e-3, 1e-15);
  EXPECT_NEAR(r.max_tangential_force, 0.0, 1e-12);
  EXPECT_EQ(sys.collision_counts(0, 1).at("host-host"), 1);
}

TEST(DemContact, ElasticFrictionlessGasConservesEnergy) {
  // e = 1 (K1 = K2), mu = 0, no gravity: the linear spring is conservative; velocity Verlet keeps
  // the total energy (kinetic + spring) bounded with no drift.
  Species s = host(1e3, 1.0, 0.0);
  Params p = base(s, NormalModel::WaltonBraun);
  p.box_lo = Vector3d::Zero();
  p.box_hi = Vector3d(0.012, 0.012, 0.012);
  const double ms = 0.5 * mass(s);
  p.dt = kPi * std::sqrt(ms / 1e3) / 100.0;
  System sys(p);
  sys.insert_random({40}, 7);
  // random velocities, deterministic
  for (int i = 0; i < sys.size(); ++i)
    sys.set_velocity(i,
                     Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)) * 0.1);
  const double e0 = sys.kinetic_energy() + sys.contact_energy();
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    sys.run(200);
    const double e = sys.kinetic_energy() + sys.contact_energy() + sys.rotational_energy();
    worst = std::max(worst, std::fabs(e - e0) / e0);
  }
  EXPECT_GT(sys.collisions().size(), 50u);  // many collisions (pairs and walls)
  EXPECT_LT(worst, 1e-4);
}

TEST(DemContact, FrictionNeverExceedsCoulombLimit) {
  Species s = host(1e3, 0.7, 0.4);
  Params p = base(s, NormalModel::WaltonBraun);
  p.gravity = Vector3d(0, 0, -9.81);
  p.box_lo = Vector3d::Zero();
  p.box_hi = Vector3d(0.01, 0.01, 0.02);
  p.dt = kPi * std::sqrt(0.5 * mass(s) / 1e3) / 25.0;
  System sys(p);
  sys.insert_random({120}, 3);
  for (int i = 0; i < sys.size(); ++i)
    sys.set_velocity(i, Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i)) * 0.2);
  sys.run(6000);
  EXPECT_LE(sys.max_friction_ratio(), 1.0 + 1e-12);
  EXPECT_GT(sys.max_friction_ratio(), 0.99);  // sliding contacts occurred
  for (const auto& r : sys.collisions()) {
    EXPECT_LE(r.max_tangential_force, 0.4 * r.max_normal_force * (1 + 1e-12) + 1e-15);
  }
}

namespace {
// Sphere launched sliding without spin on the floor: friction mu m g decelerates it and spins
// it up (J dw/dt = mu m g R, J = 2/5 m R^2) until v = w R: v_roll = 5/7 v0 at t = 2 v0/(7 mu g).
void sliding_to_rolling(NormalModel model) {
  Species s = host(2e3, 0.8, 0.3);
  s.density = 2500.0;
  Params p = base(s, model);
  p.gravity = Vector3d(0, 0, -9.81);
  p.box_lo = Vector3d(0, -0.01, 0);
  p.box_hi = Vector3d(0.1, 0.01, 0.01);
  const double m = mass(s), g = 9.81, mu = 0.3, v0 = 0.5;
  double z0;
  if (model == NormalModel::WaltonBraun) {
    p.dt = kPi * std::sqrt(m / 2e3) / 50.0;
    z0 = s.radius - m * g / 2e3;  // static overlap m g / K1
  } else {
    p.dt = 2e-6;
    const double es = 1.0 / (2 * (1 - 0.09) / 5e6);
    z0 = s.radius - std::pow(m * g / (4.0 / 3.0 * es * std::sqrt(s.radius)), 2.0 / 3.0);
  }
  System sys(p);
  sys.insert({{0, Vector3d(0.01, 0, z0), Vector3d(v0, 0, 0)}});
  const double ts = 2 * v0 / (7 * mu * g);
  const long n_half = static_cast<long>(0.5 * ts / p.dt);
  sys.run(n_half);
  EXPECT_NEAR(sys.velocity(0).x(), v0 - mu * g * sys.time(), 0.01 * v0);  // decelerates at mu g
  sys.run(static_cast<long>(1.0 * ts / p.dt));
  double vs = 0, ws = 0;
  const int navg = 2000;
  for (int k = 0; k < navg; ++k) {
    sys.step();
    vs += sys.velocity(0).x();
    ws += sys.omega(0).y() * s.radius;
  }
  EXPECT_NEAR(vs / navg, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(ws / navg, 5.0 / 7.0 * v0, 0.015 * 5.0 / 7.0 * v0);  // rolls: w R = v
  EXPECT_LE(sys.max_friction_ratio(), 1.0 + 1e-12);
}
}  // namespace

TEST(DemContact, SlidingSphereRollsAtFiveSeventhsWalton) {
  sliding_to_rolling(NormalModel::WaltonBraun);
}
TEST(DemContact, SlidingSphereRollsAtFiveSeventhsMindlin) {
  sliding_to_rolling(NormalModel::HertzMindlin);
}

namespace {
struct ObliqueRebound {
  double spin;  // sphere 0's spin about z after the contact [rad/s]
  double vt;    // the tangential relative speed after it [m/s]
  double vn;    // the normal relative speed after it [m/s]
  double e;     // the collision log's rebound / approach normal speed
};

// Sphere 1 hits sphere 0 (at rest) at speed v, angle 30 deg from the normal (x), in the x-y
// plane; `phase` in [0, 1) shifts the first touch across one time step. R = 100 um, E = 5 MPa,
// nu = 0.3, e = 0.8, mu = 0.5, dt = 1e-8 s (the LIGGGHTS 3.8 comparison of issue 14).
ObliqueRebound oblique_hertz_impact(double phase) {
  Species s;
  s.radius = 100e-6;
  s.density = 2500.0;
  s.material.youngs = 5e6;
  s.material.poisson = 0.3;
  s.material.restitution = 0.8;
  s.material.friction = 0.5;
  Params p = base(s, NormalModel::HertzMindlin);
  p.box_lo = Vector3d(-2e-3, -2e-3, -2e-3);
  p.box_hi = Vector3d(2e-3, 2e-3, 2e-3);
  p.skin = 2e-5;
  p.dt = 1e-8;
  const double v = 0.5, th = kPi / 6, vn = v * std::cos(th);
  const double gap = (20.0 + phase) * vn * p.dt;  // touch after 20 + phase steps
  System sys(p);
  sys.insert({{0, Vector3d::Zero(), Vector3d::Zero()},
              {0, Vector3d(2 * s.radius + gap, 0, 0), Vector3d(-vn, v * std::sin(th), 0)}});
  sys.run(20000);  // the contact lasts ~3000 steps
  EXPECT_EQ(sys.collisions().size(), 1u);
  // normal and tangential parts about the line of centres at the end (it has turned by ~0.04
  // rad during the contact)
  const Vector3d n = (sys.position(1) - sys.position(0)).normalized();
  const Vector3d dv = sys.velocity(1) - sys.velocity(0);
  const Vector3d t = Vector3d(-n.y(), n.x(), 0.0);
  const CollisionRecord& c = sys.collisions().front();
  return {sys.omega(0).z(), dv.dot(t), dv.dot(n), c.rebound_velocity / c.normal_velocity};
}
}  // namespace

// The oblique impact's outcome must not depend on where the first touch falls on the time grid:
// the tangential spring is capped alone at mu F_N and the dashpot dropped while sliding
// (LIGGGHTS's history model), so no spring is stored against the slip at the first instants,
// when the dashpot alone exceeds mu F_N (above ~29 deg here). The earlier law (spring + dashpot
// capped, the spring reset to (cap - dashpot)/k_t) moved the spin by 2.8 % in this test and by
// up to 68 % in issue 14's LIGGGHTS comparison; this one by < 0.02 %.
TEST(DemContact, ObliqueImpactDoesNotDependOnTheTouchPhase) {
  const ObliqueRebound ref = oblique_hertz_impact(0.0);
  EXPECT_NEAR(ref.e, 0.8, 0.01 * 0.8);  // the normal law's restitution
  // (the old law: 625.0 rad/s from 0 to 0.75, 642.4 at 0.99, back to 625.1 at 0.999)
  for (double phase : {1e-6, 0.1, 0.5, 0.9, 0.99, 0.999}) {
    const ObliqueRebound r = oblique_hertz_impact(phase);
    EXPECT_NEAR(r.spin, ref.spin, 0.005 * std::fabs(ref.spin)) << phase;
    EXPECT_NEAR(r.vt, ref.vt, 0.005 * std::fabs(ref.vt)) << phase;
    EXPECT_NEAR(r.vn, ref.vn, 0.005 * std::fabs(ref.vn)) << phase;
  }
  RecordProperty("spin_rad_s", std::to_string(ref.spin));
}

TEST(DemContact, WaltonTangentialStiffnessAndTurningPoint) {
  // 1-D check of eq 4.6 at constant F_N: loading from 0, K_T = K0 (1 - T/(mu F_N))^gamma, so
  // dT/ds = K0 (1 - T/L)^(1/3) integrates to T(s) = L [1 - (1 - 2 K0 s/(3 L))^(3/2)], full
  // sliding at s = 3 L/(2 K0). Unloading from T* restarts at K0.
  ContactHistory h;
  const Vector3d n(0, 0, 1);
  const double k0 = 100.0, fn = 1.0, mu = 0.5, L = mu * fn;
  const double ds = 1e-7;
  const int nsteps = static_cast<int>(0.5 * 1.5 * L / k0 / ds);  // half way to sliding
  for (int k = 0; k < nsteps; ++k)
    walton_tangential(h, n, Vector3d(ds, 0, 0), fn, k0, mu, 1.0 / 3.0);
  const double s = nsteps * ds;
  const double expect = L * (1 - std::pow(1 - 2 * k0 * s / (3 * L), 1.5));
  EXPECT_NEAR(h.t.x(), expect, 1e-4 * L);
  // reverse: initial stiffness K0 again
  const double t1 = h.t.x();
  walton_tangential(h, n, Vector3d(-ds, 0, 0), fn, k0, mu, 1.0 / 3.0);
  EXPECT_NEAR((t1 - h.t.x()) / ds, k0, 1e-3 * k0);
  EXPECT_NEAR(h.tstar, t1, 1e-15);
  // keep going: friction reverses and saturates at -mu F_N, never beyond
  for (int k = 0; k < 300000; ++k) {
    walton_tangential(h, n, Vector3d(-ds, 0, 0), fn, k0, mu, 1.0 / 3.0);
    ASSERT_LE(h.t.norm(), L * (1 + 1e-12));
  }
  EXPECT_NEAR(h.t.x(), -L, 1e-9);
  // perpendicular displacement adds K0 ds_perp (no memory), still capped
  ContactHistory h2;
  walton_tangential(h2, n, Vector3d(1e-4, 0, 0), fn, k0, mu, 1.0 / 3.0);
  walton_tangential(h2, n, Vector3d(0, 1e-5, 0), fn, k0, mu, 1.0 / 3.0);
  EXPECT_NEAR(h2.t.y(), k0 * 1e-5, 1e-12);
}

// The one list of normal models (contact_models.hpp): each is found by its word and its
// enumerator, the dispatch reaches its type, and a word of no model is refused with the known
// ones.
TEST(DemContact, EveryListedNormalModelIsSelectable) {
  ASSERT_EQ(normal_models().size(), NormalModels::size);
  for (const NormalModelInfo& m : normal_models()) {
    EXPECT_EQ(normal_model_named(m.name), m.model);
    EXPECT_EQ(normal_model_info(m.model).name, m.name);
    const std::string_view reached =
        with_normal_model(m.model, []<class M>(std::type_identity<M>) { return M::kName; });
    EXPECT_EQ(reached, m.name);
  }
  EXPECT_EQ(normal_model_info(NormalModel::WaltonBraun).name, "walton_braun");
  EXPECT_EQ(normal_model_info(NormalModel::HertzMindlin).name, "hertz_mindlin");
  EXPECT_EQ(Params{}.model, NormalModel::WaltonBraun);
  try {
    normal_model_named("linear");
    ADD_FAILURE() << "an unknown model was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walton_braun, hertz_mindlin"), std::string::npos)
        << e.what();
  }
}
