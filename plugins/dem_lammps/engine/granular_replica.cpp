#include "engine/granular_replica.hpp"

#include <cmath>

namespace maic::dem_lammps {

ReplicaCoeffs replica_coeffs(const GranularCoeffs& g) {
  ReplicaCoeffs c;
  const double nu2 = g.poisson * g.poisson;
  c.kn = 4.0 / 3.0 * (1.0 / ((1.0 - nu2) / g.youngs + (1.0 - nu2) / g.youngs));  // mix_stiffnessE
  c.damp = g.elastic ? 0.0 : tsuji_alpha(g.damping);
  c.kt = g.kt;
  c.x_gammat = g.x_gammat;
  c.mu = g.friction;
  return c;
}

ReplicaResult replica_contact(const ReplicaCoeffs& c, const Eigen::Vector3d& xi,
                              const Eigen::Vector3d& xj, const Eigen::Vector3d& vi,
                              const Eigen::Vector3d& vj, const Eigen::Vector3d& wi,
                              const Eigen::Vector3d& wj, double ri, double rj, double mi, double mj,
                              Eigen::Vector3d& h, double dt, bool update) {
  constexpr double kEpsilon = 1e-10;  // pair_granular.cpp's EPSILON
  const Eigen::Vector3d del = xi - xj;
  const double r = del.norm();
  const Eigen::Vector3d n = del * (1.0 / r);
  const Eigen::Vector3d vr = vi - vj;
  const double vnnr = vr.dot(n);
  const double meff = mi * mj / (mi + mj);
  const double reff = ri * rj / (ri + rj);
  const double delta = ri + rj - r;
  const double a = std::sqrt(delta * reff);
  const double knfac = c.kn * a;  // Hertz: E a
  const double fne = c.kn * delta * a;
  // tsuji: alpha sqrt(m* k_n a); velocity with coefficient 0 for an elastic pair
  const double prefactor = c.damp == 0.0 ? 0.0 : c.damp * std::sqrt(meff * knfac);
  const double fntot = fne - prefactor * vnnr;
  // relative tangential velocity at the contact: vt + n x (ri wi + rj wj)
  const Eigen::Vector3d vt = vr - vnnr * n;
  const Eigen::Vector3d wr = ri * wi + rj * wj;
  const Eigen::Vector3d vtr = vt + n.cross(wr);
  const double fscrit = c.mu * std::abs(fntot);
  const double kt = c.kt * a;  // mindlin: kt a
  const double dampt = c.x_gammat * prefactor;
  if (update) {
    const double rsht = h.dot(n);
    if (std::abs(rsht) * kt > kEpsilon * fscrit) {  // rotate into the tangent plane, keep |h|
      const double shrmag = h.norm();
      h -= rsht * n;
      const double prjmag = h.norm();
      h *= prjmag > 0.0 ? shrmag / prjmag : 0.0;
    }
    h += vtr * dt;
  }
  Eigen::Vector3d fs = -kt * h - dampt * vtr;
  double fsn = fs.norm();
  if (fsn > fscrit) {  // Coulomb: the spring reset against the slip (Luding 2008)
    if (h.norm() != 0.0) {
      h = -(fscrit * fs / fsn + dampt * vtr) / kt;  // (also at a setup, as LAMMPS does)
      fsn = fscrit;
    } else {
      fsn = 0.0;
    }
  }
  return {fntot, fsn};
}

}  // namespace maic::dem_lammps
