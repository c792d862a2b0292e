// The one list of the DEM engine's normal contact models. Everything that depends on the model
// is built from it: Params::model's values (NormalModel), a pair's coefficients (PairCoeffs
// holds every model's), the force loops (instantiated once per model, the model chosen once
// per run: System::advance), the energy and time-step queries, and dem.device's contact_model
// words and their doc. How to add a model: contact.hpp.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "engine/contact_hertz_mindlin.hpp"
#include "engine/contact_walton_braun.hpp"
#include "engine/params.hpp"

namespace maic::dem {

namespace detail {

template <class F, class M, class... Rest>
decltype(auto) visit_model(int i, F& f) {
  if constexpr (sizeof...(Rest) == 0) {
    if (i != 0) throw std::invalid_argument("dem: unknown normal contact model");
    return f(std::type_identity<M>{});
  } else {
    if (i == 0) return f(std::type_identity<M>{});
    return visit_model<F, Rest...>(i - 1, f);
  }
}

}  // namespace detail

template <class... Ms>
struct ModelList {
  static constexpr std::size_t size = sizeof...(Ms);

  template <class M>
  static constexpr int index_of() {
    static_assert((std::is_same_v<M, Ms> || ...), "the model is not in the list");
    constexpr bool same[] = {std::is_same_v<M, Ms>...};
    int i = 0;
    while (!same[i]) ++i;
    return i;
  }

  // Every model's pair coefficients side by side, so that one table serves any model.
  struct Coeffs : Ms::Coeffs... {};

  // f(std::type_identity<M>{}) for the i-th model M (a template call per model: the code f
  // instantiates is compiled for each, and i is looked at once).
  template <class F>
  static decltype(auto) visit(int i, F&& f) {
    return detail::visit_model<F, Ms...>(i, f);
  }
};

// ---- the registration: one line per model ----
using NormalModels = ModelList<WaltonBraun, HertzMindlin>;

// Params::model: the position of the model in NormalModels. An enumerator is needed only by C++
// that names the model (tests, benchmarks); the plugin selects by kName.
enum class NormalModel : int {
  WaltonBraun = NormalModels::index_of<dem::WaltonBraun>(),
  HertzMindlin = NormalModels::index_of<dem::HertzMindlin>(),
};
static_assert(NormalModel{} == NormalModel::WaltonBraun,
              "Params::model's default is the first model of the list, the thesis's");

// f(std::type_identity<M>{}) for the model M that m selects (std::invalid_argument for none).
template <class F>
decltype(auto) with_normal_model(NormalModel m, F&& f) {
  return NormalModels::visit(static_cast<int>(m), std::forward<F>(f));
}

}  // namespace maic::dem
