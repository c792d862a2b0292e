#include "engine/contact.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace maic::dem {

namespace {

template <class M>
double stiffness_of(const PairCoeffs& c) {
  return M::stiffness(c);
}

template <class... Ms>
constexpr std::array<NormalModelInfo, sizeof...(Ms)> infos(ModelList<Ms...>) {
  return {NormalModelInfo{static_cast<NormalModel>(NormalModels::index_of<Ms>()), Ms::kName,
                          Ms::kDoc, Ms::kTakesStiffness, Ms::kStiffnessLabel, Ms::kStiffnessUnit,
                          &stiffness_of<Ms>, Ms::kCollisionTimeNote}...};
}

constexpr std::array kModels = infos(NormalModels{});

}  // namespace

PairCoeffs make_pair_coeffs(const Params& p, const Material& a, const Material& b, double m_eff,
                            double r_eff, const PairOverride* over) {
  PairCoeffs c;
  c.m_eff = m_eff;
  c.r_eff = r_eff;
  c.restitution = 0.5 * (a.restitution + b.restitution);
  c.friction = 0.5 * (a.friction + b.friction);
  if (over && !std::isnan(over->restitution)) c.restitution = over->restitution;
  if (over && !std::isnan(over->friction)) c.friction = over->friction;
  if (!(c.friction >= 0.0)) throw std::invalid_argument("dem: friction must be >= 0");
  if (!(c.restitution > 0.0 && c.restitution <= 1.0))
    throw std::invalid_argument("dem: restitution must be in (0, 1]");
  with_normal_model(p.model, [&]<class M>(std::type_identity<M>) {
    typename M::Coeffs& k = c;
    k = M::pair_coeffs(p, a, b, c, over);
    c.collision_time = M::collision_time(p, c, k);
  });
  return c;
}

double normal_elastic_energy(const Params& p, const PairCoeffs& c, const ContactHistory& h,
                             double alpha) {
  if (alpha <= 0.0) return 0.0;
  return with_normal_model(
      p.model, [&]<class M>(std::type_identity<M>) { return M::elastic_energy(c, c, h, alpha); });
}

std::span<const NormalModelInfo> normal_models() {
  return kModels;
}

const NormalModelInfo& normal_model_info(NormalModel m) {
  const auto i = static_cast<std::size_t>(m);
  if (i >= kModels.size()) throw std::invalid_argument("dem: unknown normal contact model");
  return kModels[i];
}

NormalModel normal_model_named(std::string_view name) {
  std::string known;
  for (const NormalModelInfo& m : kModels) {
    if (m.name == name) return m.model;
    known += (known.empty() ? "" : ", ") + std::string(m.name);
  }
  throw std::invalid_argument("dem: unknown normal contact model '" + std::string(name) +
                              "' (known: " + known + ")");
}

}  // namespace maic::dem
