// Parameters of the DEM engine (SI units throughout: m, kg, s, N, Pa, T, A, A m^2).
//
// The engine is standalone: standard library, Eigen and OpenMP only (no framework headers).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/field_map.hpp"

namespace maic::dem {

// Contact material. Pair values are mixed from the two materials (see contact.hpp).
struct Material {
  double youngs = 5.0e6;     // Young's modulus E [Pa] (Hertz–Mindlin)
  double poisson = 0.3;      // Poisson ratio nu [-] (Hertz–Mindlin)
  double restitution = 0.8;  // normal coefficient of restitution e [-] (both models)
  double friction = 0.5;     // Coulomb sliding friction mu [-] (both models)
  double kn = 0.0;           // Walton–Braun loading stiffness K1 [N/m] (required for WB)
};

struct Species {
  std::string name = "host";
  double radius = 100e-6;   // [m]
  double density = 1190.0;  // [kg/m^3]
  Material material;
  double dipole = 0.0;  // point-dipole moment magnitude [A m^2] (0: non-magnetic);
                        // 0.26 emu = 2.6e-4 A m^2 (1 emu = 1e-3 A m^2)
};

// The normal contact model: its values are listed with the models, in contact_models.hpp.
enum class NormalModel : int;

// Hertz–Mindlin damping coefficient from the restitution e:
//  Exact    : the dimensionless coefficient c(e) of  x'' = -x^{3/2} - c x^{1/4} x'  solved
//  numerically
//             so that the rebound is exactly e (Tsuji, Tanaka & Ishida 1992 computed alpha(e) the
//             same way; e is velocity independent for this force law).
//  Liggghts : the closed form of the LIGGGHTS 'hertz' model, beta = ln e / sqrt(ln^2 e + pi^2),
//             gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*). Derived for a linear spring, it gives
//             this Hertz law the nominal e as well (to < 1e-5, tested; LIGGGHTS 3.8 and maic
//             agree to 5e-7); kept so that LIGGGHTS decks carry over coefficient for coefficient.
enum class HertzDamping { Exact, Liggghts };

enum class FieldMode {
  None,
  Solenoid,  // infinite solenoid, uniform: B = mu0 N I0 sin(2 pi f t + phi) z (thesis eq 4.17)
  Rotating,  // uniform field of magnitude mu0 N I0 rotating in the (u, v) plane at f
  FiniteSolenoid,  // exact field of a finite solenoid (radius, length, centre, axis), current
                   // I0 sin(2 pi f t + phi); gradient force grad(m.B) acts
  Map,             // a tabulated field (FieldMap), times the current's sin(2 pi f t + phi)
                   // (current: a factor on the map's values); gradient force grad(m.B) acts
  Loops,           // circular current loops (each: centre, axis, radius, turns, own phase),
                   // current I0 sin(2 pi f t + phi + phase_k): a coil of any shape, or two sets
                   // in quadrature for a rotating field; gradient force grad(m.B) acts
};

// One circular current loop of FieldMode::Loops (`turns` windings at one place).
struct CurrentLoop {
  Eigen::Vector3d centre{0.0, 0.0, 0.0};  // [m]
  Eigen::Vector3d axis{0.0, 0.0, 1.0};    // unit normal; the current circulates right-handed
  double radius = 0.0;                    // [m]
  double turns = 1.0;                     // windings carrying the current [-]
  double phase = 0.0;                     // added to phi [rad]
};

struct FieldParams {
  FieldMode mode = FieldMode::None;
  double turns_per_m = 0.0;          // N [1/m]
  double current = 0.0;              // I0 [A]
  double frequency = 0.0;            // f [Hz]
  double phase = 0.0;                // phi [rad]; f = 0, phi = pi/2 gives a steady field
  Eigen::Vector3d u{1.0, 0.0, 0.0};  // Rotating: B = B0 [cos(2 pi f t + phi) u + sin(..) v]
  Eigen::Vector3d v{0.0, 0.0, 1.0};
  double radius = 0.05;                   // FiniteSolenoid winding radius a [m]
  double length = 0.1;                    // FiniteSolenoid length L [m]
  Eigen::Vector3d centre{0.0, 0.0, 0.0};  // FiniteSolenoid centre [m]
  Eigen::Vector3d axis{0.0, 0.0, 1.0};    // FiniteSolenoid axis (unit)
  std::vector<CurrentLoop> loops;         // Loops
  std::shared_ptr<const FieldMap> map;    // Map (shared: the grid is not copied per System)
  // Switch-on time [s]: B = 0 before t_on, and the phase runs from it (t - t_on replaces t in
  // every mode), so that a bed can settle under gravity before the coil is switched on.
  double t_on = 0.0;
};

// Contact values of one species pair that replace the mixing rules of contact.hpp (the thesis
// gives one spring set per contact class, magnet-host, host-host, ...). NaN: mixed as usual.
struct PairOverride {
  int a = 0, b = 0;  // species indices; b = -1: the walls
  double restitution = std::numeric_limits<double>::quiet_NaN();  // e [-]
  double friction = std::numeric_limits<double>::quiet_NaN();     // mu [-]
  double kn = std::numeric_limits<double>::quiet_NaN();           // Walton–Braun K1 [N/m]
};

struct Params {
  std::vector<Species> species;
  std::vector<PairOverride> pair_overrides;  // at most one per pair
  Material wall;                             // material of the six box walls
  Eigen::Vector3d box_lo{0.0, 0.0, 0.0};
  Eigen::Vector3d box_hi{0.025, 0.025, 0.06};  // thesis 2.5 x 2.5 x 6 cm
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};    // [m/s^2]

  NormalModel model{};  // the first model of contact_models.hpp: Walton–Braun
  HertzDamping damping = HertzDamping::Exact;
  double walton_gamma = 1.0 / 3.0;  // exponent gamma of thesis eq 4.6 (0: linear)
  double kt_ratio = 2.0 / 7.0;      // Walton K0 = kt_ratio K1 (2/7: equal normal and tangential
                                    // oscillation periods for solid spheres)
  double v_ref = 1.0;  // Hertz reference impact speed for the collision-time check [m/s]

  // van der Waals (thesis eqs 4.3, 4.4): F = A R1 R2 / (6 z^2 (R1+R2)), wall F = A R / (6 z^2)
  double hamaker = 0.0;        // A [J] (0: off; typical 1e-19)
  double vdw_min_sep = 4e-10;  // z floor in contact [m] (thesis 4 A; Israelachvili 1.65 A)
  double vdw_cutoff = 0.0;     // acts for surface gap < vdw_cutoff [m]

  FieldParams field;
  bool dipole_dipole = true;
  double dipole_cutoff = std::numeric_limits<double>::infinity();  // centre distance [m]

  double dt = 1e-6;         // time step [s]
  double dt_safety = 20.0;  // dt <= t_c / dt_safety for the stiffest pair
  double skin = 1e-4;       // neighbour-list skin [m]
  int threads = 0;          // OpenMP threads (0: runtime default)
  // With two threads or more: every balance_interval steps (0: never) the thread split is made
  // again when a thread's measured time exceeds the mean by more than balance_tolerance (a
  // fraction; < 0: at every check, for the tests). The split decides who computes what, never
  // the order of a sum, so neither changes a result.
  int balance_interval = 50;
  double balance_tolerance = 0.04;
  bool collision_log = true;
  // Integrate the orientation of every sphere (true) or only of the magnets (false). A sphere's
  // orientation does not enter its dynamics (isotropic inertia, no dipole); LIGGGHTS' and
  // LAMMPS' nve/sphere do not track it. false saves ~10 % of a step of non-magnetic spheres and
  // leaves their orientation() at its initial value.
  bool rotate_all = true;
  // Every pair force by the scalar code (system_pair_forces.hpp), not Hertz–Mindlin's lanes
  // (pair_kernel.hpp): the same bits, slower; for the tests that compare the two.
  bool scalar_pairs = false;
};

// Explicit placement of one particle.
struct ParticleInit {
  int species = 0;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d dipole_dir{0.0, 0.0, 1.0};  // space-frame direction at t = 0 (magnets only)
};

// One contact from first touch (overlap > 0) to separation (overlap <= 0).
struct CollisionRecord {
  std::string pair_type;         // species names ordered by species index, wall last: "magnet-host"
  int i = -1, j = -1;            // particle ids; j = -1 for a wall
  int wall = -1;                 // wall index 0..5 (x-, x+, y-, y+, z-, z+) or -1
  double t_start = 0.0;          // [s]
  double duration = 0.0;         // [s]
  double normal_velocity = 0.0;  // approach speed along the normal at first touch [m/s] (>0)
  double max_normal_force = 0.0;      // [N]
  double max_overlap = 0.0;           // [m]
  double max_tangential_force = 0.0;  // [N]
  double rebound_velocity = 0.0;      // separation speed along the normal at the end [m/s] (>0)
  double reduced_mass = 0.0;          // m* [kg]
  double effective_radius = 0.0;      // R* [m]
};

}  // namespace maic::dem
