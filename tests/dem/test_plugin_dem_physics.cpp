// Physics of dem.device that can fail, through the plugin (parameters in, tables out): the
// restitution and Hertz duration of a two-sphere collision, and a magnet in a rotating field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dem_plugin_support.hpp"

namespace {

using dem_test::device;
using dem_test::kMu0;
using dem_test::kPi;
using dem_test::param;
using dem_test::vec;
using maic::Table;
using maic::Value;

// Two equal spheres approaching head-on along x at +-v/2, no gravity, no friction.
Value::Map head_on(const Value::Map& species, double radius, double v, double gap) {
  const double L = 8 * radius + 2 * gap;
  const double c = 0.5 * L;
  const double dx = radius + 0.5 * gap;
  auto placed = [&](double x, double vx) {
    return Value(Value::Map{
        {"species", Value("s")}, {"position", vec(x, c, c)}, {"velocity", vec(vx, 0, 0)}});
  };
  return {{"box", Value(Value::Map{{"x", Value(L)}, {"y", Value(L)}, {"z", Value(L)}})},
          {"species", Value(Value::List{Value(species)})},
          {"particles", Value(Value::List{placed(c - dx, 0.5 * v), placed(c + dx, -0.5 * v)})},
          {"gravity", Value(0.0)},
          {"settle", Value(0.0)}};
}

struct Rebound {
  double e_log;     // rebound / approach normal speed from the collision log
  double e_speeds;  // final |v| / initial |v| from mean_speeds
  double duration;  // contact duration [s]
  std::size_t collisions;
};

Rebound collide(Value::Map p, double v, double duration) {
  param(p, "duration") = Value(duration);
  param(p, "sample_every") = Value(duration);
  auto out = maic::invoke(device(), p);
  const Table& c = std::get<Table>(out.at("collisions"));
  const Table& s = std::get<Table>(out.at("mean_speeds"));
  Rebound r{};
  r.collisions = c.rows();
  if (c.rows() == 0) return r;
  EXPECT_EQ(c.str("pair")[0], "s-s");
  r.e_log = c.f64("rebound_velocity")[0] / c.f64("normal_velocity")[0];
  r.e_speeds = s.f64("translational").back() / (0.5 * v);
  r.duration = c.f64("duration")[0];
  return r;
}

// Hertz 1882 (Johnson, Contact Mechanics, eq. 11.24): an elastic collision of spheres lasts
// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5), v the approach speed; E* = E / (2 (1 - nu^2)) for
// equal materials. With damping chosen for e (Tsuji et al. 1992), the rebound is e.
TEST(DemDevicePluginPhysics, HertzMindlinCollisionReboundsAtTheRequestedRestitution) {
  const double R = 0.5e-3, rho = 1190, E = 3.3e9, nu = 0.35, v = 1.0;
  auto species = [&](double e) {
    return Value::Map{{"name", Value("s")},         {"count", Value(0)},
                      {"radius", Value(R)},         {"density", Value(rho)},
                      {"youngs_modulus", Value(E)}, {"poisson_ratio", Value(nu)},
                      {"restitution", Value(e)},    {"friction", Value(0.0)}};
  };
  auto p = [&](double e) {
    Value::Map m = head_on(species(e), R, v, 0.2e-3);
    param(m, "contact_model") = Value("hertz_mindlin");
    param(m, "time_step") = Value("0.1 us");
    return m;
  };
  for (double e : {0.5, 0.7, 0.9}) {
    const Rebound r = collide(p(e), v, 1e-3);
    ASSERT_EQ(r.collisions, 1u) << e;
    EXPECT_NEAR(r.e_log, e, 0.01 * e);
    EXPECT_NEAR(r.e_speeds, e, 0.01 * e);
  }
  const double m_eff = 0.5 * 4.0 / 3.0 * kPi * R * R * R * rho, r_eff = 0.5 * R;
  const double e_eff = E / (2 * (1 - nu * nu));
  const double tc = 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
  const Rebound elastic = collide(p(1.0), v, 1e-3);
  EXPECT_NEAR(elastic.e_log, 1.0, 1e-3);
  EXPECT_NEAR(elastic.duration, tc, 0.01 * tc);
}

// stiffness_scale multiplies the moduli: a Hertz collision then lasts (scale)^(-2/5) as long
// (t_c ~ E*^(-2/5)); time_step 0 picks t_c / 25 of the stiffest pair at the engine's 1 m/s
// reference speed, which resolves the collision (here at 1 m/s: 25 steps) and keeps its
// restitution.
TEST(DemDevicePluginPhysics, StiffnessScaleAndAutomaticTimeStep) {
  const double R = 0.5e-3, rho = 1190, E = 3.3e9, nu = 0.35, v = 1.0, e = 0.7;
  const Value::Map species{{"name", Value("s")},         {"count", Value(0)},
                           {"radius", Value(R)},         {"density", Value(rho)},
                           {"youngs_modulus", Value(E)}, {"poisson_ratio", Value(nu)},
                           {"restitution", Value(e)},    {"friction", Value(0.0)}};
  auto run = [&](double scale) {
    Value::Map m = head_on(species, R, v, 0.2e-3);
    param(m, "contact_model") = Value("hertz_mindlin");
    param(m, "time_step") = Value(0.0);
    param(m, "stiffness_scale") = Value(scale);
    param(m, "duration") = Value(2e-3);
    param(m, "sample_every") = Value(2e-3);
    auto out = maic::invoke(device(), m);
    return std::get<Table>(out.at("collisions"));
  };
  const Table stiff = run(1.0), soft = run(0.01);
  ASSERT_EQ(stiff.rows(), 1u);
  ASSERT_EQ(soft.rows(), 1u);
  // (each logged duration resolves whole steps of t_c / 25: 2 steps of slack in the ratio)
  EXPECT_NEAR(soft.f64("duration")[0] / stiff.f64("duration")[0], std::pow(100.0, 0.4), 0.08 * 6.3);
  for (const Table* t : {&stiff, &soft}) {
    const double dt = std::stod(t->meta.at("time_step"));
    EXPECT_TRUE(t->meta.at("time_step").find("automatic") != std::string::npos);
    EXPECT_GE(t->f64("duration")[0] / dt, 24.0);  // t_c / 25 at the 1 m/s of this impact
    EXPECT_NEAR(t->f64("rebound_velocity")[0] / t->f64("normal_velocity")[0], e, 0.01 * e);
  }
  EXPECT_EQ(soft.meta.at("stiffness_scale"), "0.01");
}

// Walton-Braun (thesis eq 4.5): e = sqrt(K1/K2). The loading and unloading quarter periods
// (pi/2) sqrt(m*/K1) and (pi/2) sqrt(m*/K2) end at the residual overlap alpha0 = alpha_max
// (1 - e^2), alpha_max = v sqrt(m*/K1), where the force is zero; the spheres then coast
// force-free through the dent at e v (Walton & Braun 1986). The log reports the time of
// non-zero force, (pi/2) (sqrt(m*/K1) + sqrt(m*/K2)) = (pi/2) (1 + e) sqrt(m*/K1), not the
// (1 - e^2)/e sqrt(m*/K1) of coasting after it (64 % more at e = 0.5). At the time step of
// workflows/dem_mixture.yaml for its stiffest pair (PMMA hosts of 200 um, K1 = 100 N/m).
TEST(DemDevicePluginPhysics, WaltonBraunRestitutionAtTheMixtureTimeStep) {
  const double R = 100e-6, rho = 1190, K1 = 100, e = 0.8, v = 0.5;
  const Value::Map host{{"name", Value("s")},      {"count", Value(0)},
                        {"radius", Value(R)},      {"density", Value(rho)},
                        {"restitution", Value(e)}, {"friction", Value(0.0)},
                        {"stiffness", Value(K1)}};
  Value::Map p = head_on(host, R, v, 20e-6);
  param(p, "time_step") = Value("0.5 us");
  const Rebound r = collide(p, v, 0.2e-3);
  ASSERT_EQ(r.collisions, 1u);
  EXPECT_NEAR(r.e_log, e, 0.01 * e);
  EXPECT_NEAR(r.e_speeds, e, 0.01 * e);
  const double m_eff = 0.5 * 4.0 / 3.0 * kPi * R * R * R * rho;
  const double tc = 0.5 * kPi * (std::sqrt(m_eff / K1) + std::sqrt(m_eff * e * e / K1));
  EXPECT_NEAR(r.duration, tc, 1.5 * 0.5e-6);  // the log resolves whole steps
}

// stiffness_scale reaches the walls: a Walton-Braun sphere-wall contact (wall_stiffness and the
// sphere's stiffness both scaled, K1 with them) lasts (pi/2) (1 + e) sqrt(m / K1), i.e. a
// quarter of the stiffness doubles it.
TEST(DemDevicePluginPhysics, StiffnessScaleReachesTheWalls) {
  const double R = 100e-6, rho = 1190, K = 100, e = 0.8, v = 0.2, L = 2e-3;
  const Value::Map sphere{{"name", Value("s")},      {"count", Value(0)},
                          {"radius", Value(R)},      {"density", Value(rho)},
                          {"restitution", Value(e)}, {"friction", Value(0.0)},
                          {"stiffness", Value(K)}};
  auto wall_duration = [&](double scale) {
    Value::Map p{{"box", Value(Value::Map{{"x", Value(L)}, {"y", Value(L)}, {"z", Value(L)}})},
                 {"species", Value(Value::List{Value(sphere)})},
                 {"particles",
                  Value(Value::List{Value(Value::Map{{"species", Value("s")},
                                                     {"position", vec(R + 20e-6, 0.5 * L, 0.5 * L)},
                                                     {"velocity", vec(-v, 0, 0)}})})},
                 {"gravity", Value(0.0)},
                 {"settle", Value(0.0)},
                 {"wall_stiffness", Value(K)},
                 {"wall_restitution", Value(e)},
                 {"stiffness_scale", Value(scale)},
                 {"time_step", Value("0.05 us")},
                 {"duration", Value(0.4e-3)},
                 {"sample_every", Value(0.4e-3)}};
    const Table c = std::get<Table>(maic::invoke(device(), p).at("collisions"));
    EXPECT_EQ(c.rows(), 1u) << scale;
    EXPECT_EQ(c.str("pair")[0], "s-wall");
    return c.rows() ? c.f64("duration")[0] : 0.0;
  };
  const double m = 4.0 / 3.0 * kPi * R * R * R * rho;
  const double k1 = 2 * K * K / (K + K);  // the sphere's and the wall's springs in series
  for (double scale : {1.0, 0.25}) {
    const double tc = 0.5 * kPi * (1 + e) * std::sqrt(m / (scale * k1));
    EXPECT_NEAR(wall_duration(scale), tc, 1.5 * 0.05e-6) << scale;
  }
}

// A free magnet (0.26 emu, 2.36 mm, thesis sec. 4.3) in a uniform field of magnitude B rotating
// at W in the x-z plane, starting at rest along the field. In the field's frame the lag phi
// obeys J phi'' = -m B sin(phi) with phi'(0) = -W, whose integral (J/2) phi'^2 - m B cos(phi)
// bounds the spin w = W + phi': for W < 2 w0 (w0 = sqrt(m B / J)) the magnet follows with a
// bounded lag, its spin between 0 and 2 W and W on average; above, it slips, its spin never
// exceeding W - sqrt(W^2 - 4 w0^2).
TEST(DemDevicePluginPhysics, MagnetFollowsASlowRotatingFieldAndSlipsBehindAFastOne) {
  const double R = 1.18e-3, rho = 4700, m = 2.6e-4, N = 5600, I = 5;
  const double mass = 4.0 / 3.0 * kPi * R * R * R * rho, J = 0.4 * mass * R * R;
  const double w0 = std::sqrt(m * kMu0 * N * I / J);  // ~713 rad/s
  const Value::Map magnet{{"name", Value("magnet")},   {"count", Value(0)},
                          {"radius", Value(R)},        {"density", Value(rho)},
                          {"dipole_moment", Value(m)}, {"stiffness", Value("1000 N/m")}};
  auto run = [&](double f, double duration, double every) {
    Value::Map p{
        {"box",
         Value(Value::Map{{"x", Value("1 cm")}, {"y", Value("1 cm")}, {"z", Value("1 cm")}})},
        {"species", Value(Value::List{Value(magnet)})},
        {"particles", Value(Value::List{Value(Value::Map{{"species", Value("magnet")},
                                                         {"position", vec(5e-3, 5e-3, 5e-3)},
                                                         {"dipole_direction", vec(1, 0, 0)}})})},
        {"gravity", Value(0.0)},
        {"field_mode", Value("rotating")},
        {"turns_per_metre", Value(N)},
        {"current", Value(I)},
        {"frequency", Value(f)},
        {"settle", Value(0.0)},
        {"duration", Value(duration)},
        {"time_step", Value("5 us")},
        {"sample_every", Value(every)}};
    auto out = maic::invoke(device(), p);
    return std::get<Table>(out.at("mean_speeds")).f64("rotational");
  };
  {
    const double W = 2 * kPi * 20;  // 0.18 w0
    const auto w = run(20, 0.25, 0.05e-3);
    double sum = 0, peak = 0;
    for (double x : w) {
      sum += x;
      peak = std::max(peak, x);
    }
    EXPECT_NEAR(sum / w.size(), W, 0.02 * W);
    EXPECT_LT(peak, 2 * W * 1.002);
    EXPECT_GT(peak, 2 * W * 0.97);
  }
  {
    const double f = 300, W = 2 * kPi * f;  // 2.6 w0
    const auto w = run(f, 0.05, 0.01e-3);
    const double bound = W - std::sqrt(W * W - 4 * w0 * w0);
    double sum = 0, peak = 0;
    for (double x : w) {
      sum += x;
      peak = std::max(peak, x);
    }
    EXPECT_LT(peak, bound * 1.01);
    EXPECT_GT(peak, bound * 0.95);
    EXPECT_LT(sum / w.size(), 0.25 * W);
  }
}

// The field as a user gives and sees it: `field_strength: 35 mT` (at the box centre by default)
// instead of a current, in every mode; the `field` table has the amplitude at the centre and on
// the mid-plane. For the infinite solenoid the current is B / (mu0 N); for the finite one the
// table's centre value is the requested 35 mT and the field falls toward the coil's ends. A
// current given too, field_strength without a field, a loops mode without loops and a
// field_point on a loop's wire are errors at the parameter.
TEST(DemDevicePluginPhysics, FieldStrengthSetsTheCurrentAndTheFieldTableShowsIt) {
  const Value::Map magnet{{"name", Value("magnet")},        {"count", Value(1)},
                          {"radius", Value(1.18e-3)},       {"density", Value(4700.0)},
                          {"dipole_moment", Value(2.6e-4)}, {"stiffness", Value("1000 N/m")}};
  auto params = [&](const char* mode) {
    return Value::Map{
        {"box",
         Value(Value::Map{{"x", Value("2.5 cm")}, {"y", Value("2.5 cm")}, {"z", Value("6 cm")}})},
        {"species", Value(Value::List{Value(magnet)})},
        {"field_mode", Value(mode)},
        {"turns_per_metre", Value(5600.0)},
        {"frequency", Value("60 Hz")},
        {"field_strength", Value("35 mT")},
        {"duration", Value(1e-4)},
        {"time_step", Value(1e-5)},
        {"settle", Value(0.0)}};
  };
  {
    const auto out = maic::invoke(device(), params("solenoid"));
    const Table& f = std::get<Table>(out.at("field"));
    ASSERT_EQ(f.rows(), 1u + 121u);
    EXPECT_EQ(f.str("where")[0], "centre");
    EXPECT_NEAR(f.f64("B_peak")[0], 0.035, 1e-12);
    for (double b : f.f64("B_peak")) EXPECT_NEAR(b, 0.035, 1e-12);  // uniform
    EXPECT_NEAR(std::stod(f.meta.at("current")), 0.035 / (kMu0 * 5600), 1e-5);
  }
  {
    Value::Map p = params("finite_solenoid");
    param(p, "coil_radius") = Value("3 cm");
    param(p, "coil_length") = Value("5 cm");
    const auto out = maic::invoke(device(), p);
    const Table& f = std::get<Table>(out.at("field"));
    EXPECT_NEAR(f.f64("B_peak")[0], 0.035, 1e-9);
    EXPECT_NEAR(f.f64("Bz")[0], 0.035, 1e-9);  // along the axis at the peak instant
    // on the mid-plane's axis line (x = box/2: grid column 5), |B| falls from the centre out
    double top = 0, mid = 0;
    for (std::size_t i = 1; i < f.rows(); ++i)
      if (std::fabs(f.f64("x")[i] - 0.0125) < 1e-9) {
        if (std::fabs(f.f64("z")[i] - 0.06) < 1e-9) top = f.f64("B_peak")[i];
        if (std::fabs(f.f64("z")[i] - 0.03) < 1e-9) mid = f.f64("B_peak")[i];
      }
    EXPECT_NEAR(mid, 0.035, 1e-9);
    EXPECT_LT(top, 0.6 * mid);  // 3 cm from the centre, 0.5 cm beyond the coil's end
    // at the coil's centre |B| is stationary by symmetry (the scale elsewhere: ~1 T/m)
    EXPECT_LT(f.f64("grad_B_peak")[0], 1e-4);
  }
  auto error = [&](Value::Map p) -> std::string {
    try {
      maic::invoke(device(), p);
    } catch (const maic::InputError& e) {
      return e.message;
    }
    return "no error";
  };
  Value::Map both = params("solenoid");
  param(both, "current") = Value(5.0);
  EXPECT_NE(error(both).find("current: give either current or field_strength"), std::string::npos)
      << error(both);
  EXPECT_NE(error(params("off")).find("field_strength: field_mode is off"), std::string::npos);
  EXPECT_NE(error(params("loops")).find("loops: field_mode loops needs at least one loop"),
            std::string::npos);
  // a loop (axis x, 1 cm radius) whose wire passes 5 um into the box's floor, and one that only
  // touches it from below (allowed); a field_point on a wire (the floor's centre)
  auto loop_below = [&](double z) {
    Value::Map p = params("loops");
    const Value::List centre{Value(0.0125), Value(0.0125), Value(z)};
    const Value::List axis{Value(1.0), Value(0.0), Value(0.0)};
    param(p, "loops") = Value(Value::List{Value(
        Value::Map{{"centre", Value(centre)}, {"axis", Value(axis)}, {"radius", Value("1 cm")}})});
    return p;
  };
  const std::string through = error(loop_below(-0.01 + 5e-6));
  EXPECT_NE(through.find("loops[0]: the loop's wire passes through the container"),
            std::string::npos)
      << through;
  Value::Map touching = loop_below(-0.01);
  EXPECT_EQ(error(touching), "no error");
  param(touching, "field_point") = Value(Value::List{Value(0.0125), Value(0.0125), Value(0.0)});
  const std::string on_wire = error(touching);
  EXPECT_NE(on_wire.find("field_point: on the wire of loops[0]"), std::string::npos) << on_wire;
}

}  // namespace
