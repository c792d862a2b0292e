// Construction of a System: validation of the parameters, the table of pair coefficients and
// the time-step check made from it, and the per-particle values derived from the species
// (added particles, and the whole set again after a load). The rest of System is listed in
// system.hpp.
#include "engine/system.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/system_detail.hpp"

namespace maic::dem {

System::System(Params p)
    : params_(std::move(p)),
      species_count_(static_cast<int>(params_.species.size())),
      field_(params_.field) {
  if (species_count_ == 0) throw std::invalid_argument("dem: no species");
  if (!(params_.dt > 0.0)) throw std::invalid_argument("dem: dt must be > 0");
  if (params_.balance_interval < 0 || std::isnan(params_.balance_tolerance))
    throw std::invalid_argument(
        "dem: balance_interval must be >= 0 steps (0: never) and balance_tolerance a number");
  if ((params_.box_hi - params_.box_lo).minCoeff() <= 0.0)
    throw std::invalid_argument("dem: empty box");
  // a particle can never leave the map (its lookup would throw inside the force loop)
  if (params_.field.mode == FieldMode::Map &&
      !(params_.field.map->contains(params_.box_lo) && params_.field.map->contains(params_.box_hi)))
    throw std::invalid_argument("dem: the field map does not cover the box");
  for (const auto& s : params_.species)
    if (!(s.radius > 0.0 && s.density > 0.0))
      throw std::invalid_argument("dem: species '" + s.name + "' needs radius, density > 0");
  build_coeff_table();
  vdw_range_ = params_.hamaker > 0.0 ? std::max(params_.vdw_cutoff, 0.0) : 0.0;
  check_time_step();
}

// Every species pair and species-wall pair, mixed from the materials unless overridden.
void System::build_coeff_table() {
  const int ns = species_count_;
  // the override of pair (a, b), b >= a or b = -1
  std::vector<const PairOverride*> over(static_cast<std::size_t>(ns * (ns + 1)), nullptr);
  for (const PairOverride& o : params_.pair_overrides) {
    int a = o.a, b = o.b;
    if (b >= 0 && b < a) std::swap(a, b);
    if (a < 0 || a >= ns || b < -1 || b >= ns)
      throw std::invalid_argument("dem: pair override names a species index out of range");
    auto& slot = over[static_cast<std::size_t>(coeff_index(a, b))];
    if (slot) throw std::invalid_argument("dem: two overrides of the pair " + pair_type(a, b));
    slot = &o;
  }
  coeff_table_.resize(static_cast<std::size_t>(ns * (ns + 1)));
  for (int a = 0; a < ns; ++a) {
    const Species& sa = params_.species[a];
    const double ma = detail::sphere_mass(sa);
    for (int b = -1; b < ns; ++b) {
      const PairOverride* o =
          over[static_cast<std::size_t>(b >= 0 && b < a ? coeff_index(b, a) : coeff_index(a, b))];
      if (b < 0) {
        coeff_table_[coeff_index(a, b)] =
            make_pair_coeffs(params_, sa.material, params_.wall, ma, sa.radius, o);
      } else {
        const Species& sb = params_.species[b];
        const double mb = detail::sphere_mass(sb);
        coeff_table_[coeff_index(a, b)] =
            make_pair_coeffs(params_, sa.material, sb.material, ma * mb / (ma + mb),
                             sa.radius * sb.radius / (sa.radius + sb.radius), o);
      }
    }
  }
}

std::string System::pair_type(int si, int sj) const {
  if (sj < 0) return params_.species[si].name + "-wall";
  if (sj < si) std::swap(si, sj);
  return params_.species[si].name + "-" + params_.species[sj].name;
}

double System::max_time_step() const {
  double tmin = 1e300;
  for (int a = 0; a < species_count_; ++a)
    for (int b = -1; b < species_count_; ++b)
      if (b < 0 || b >= a) tmin = std::min(tmin, coeff_table_[coeff_index(a, b)].collision_time);
  return tmin / params_.dt_safety;
}

double System::max_time_step(Params p) {
  p.dt = std::numeric_limits<double>::min();  // a probe: any dt passes the check
  return System(std::move(p)).max_time_step();
}

void System::check_time_step() const {
  double tmin = 1e300;
  std::string worst;
  for (int a = 0; a < species_count_; ++a)
    for (int b = -1; b < species_count_; ++b) {
      if (b >= 0 && b < a) continue;
      const double tc = coeff_table_[coeff_index(a, b)].collision_time;
      if (tc < tmin) {
        tmin = tc;
        worst = pair_type(a, b);
      }
    }
  const double safe = tmin / params_.dt_safety;
  if (params_.dt > safe) {
    std::ostringstream os;
    os.precision(4);
    os << "dem: time step " << params_.dt << " s exceeds t_c/" << params_.dt_safety << " for pair '"
       << worst << "' (collision time t_c = " << tmin << " s"
       << normal_model_info(params_.model).collision_time_note << "); use dt <= " << safe << " s";
    throw std::invalid_argument(os.str());
  }
}

void System::add_particle(int s, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                          const Eigen::Vector3d& w, const Eigen::Quaterniond& q,
                          const Eigen::Vector3d& mb) {
  if (s < 0 || s >= species_count_) throw std::invalid_argument("dem: bad species index");
  detail::ParticleState& ps = particles_;
  ps.position.push_back(x);
  ps.velocity.push_back(v);
  ps.omega.push_back(w);
  ps.orientation.push_back(q.normalized());
  ps.force.push_back(Eigen::Vector3d::Zero());
  ps.torque.push_back(Eigen::Vector3d::Zero());
  ps.body_dipole.push_back(mb);
  ps.species.push_back(s);
  walls_.history.resize(walls_.history.size() + 6);
  walls_.log.resize(walls_.log.size() + 6);
  derive_particle(ps.position.size() - 1);
  forces_valid_ = false;
  ps.position_at_build.clear();  // force a neighbour rebuild
}

void System::derive_per_particle() {
  const std::size_t n = particles_.position.size();
  properties_ = detail::ParticleProperties{};
  walls_.active_mask.clear();
  for (std::size_t i = 0; i < n; ++i) derive_particle(i);
}

void System::derive_particle(std::size_t i) {  // appends particle i's derived values
  const Species& sp = params_.species[static_cast<std::size_t>(particles_.species[i])];
  detail::ParticleProperties& pp = properties_;
  const double m = detail::sphere_mass(sp);
  pp.mass.push_back(m);
  pp.inertia.push_back(0.4 * m * sp.radius * sp.radius);  // solid sphere J = 2/5 m R^2
  pp.radius.push_back(sp.radius);
  pp.inv_mass.push_back(1.0 / m);
  pp.inv_inertia.push_back(1.0 / pp.inertia.back());
  pp.magnet_index.push_back(-1);
  if (sp.dipole != 0.0) {
    pp.magnet_index.back() = static_cast<int>(pp.magnets.size());
    pp.magnets.push_back(static_cast<int>(i));
  }
  std::uint8_t mask = 0;
  for (int w = 0; w < 6; ++w)
    if (walls_.history[6 * i + static_cast<std::size_t>(w)].active)
      mask |= static_cast<std::uint8_t>(1u << w);
  walls_.active_mask.push_back(mask);
}

void System::step() {
  run(1);
}

void System::run(long nsteps) {
  if (adopted_)
    throw std::logic_error(
        "dem: this System holds another integrator's state (adopt_state) and "
        "does not step");
  if (nsteps > 0) advance(nsteps);
}

}  // namespace maic::dem
