#include "engine/transfer.hpp"

#include <algorithm>
#include <stdexcept>

namespace maic::coating {

Transfer transfer_probability(const std::vector<std::int64_t>& bonded,
                              const std::vector<double>& speed, std::vector<double> v_crit) {
  if (bonded.size() != speed.size())
    throw std::invalid_argument("transfer_probability: bonded and speed differ in length");
  if (bonded.empty()) throw std::domain_error("transfer_probability: no collisions");
  for (double v : v_crit)
    if (!(v > 0)) throw std::invalid_argument("transfer_probability: v_crit must be > 0");
  std::sort(v_crit.begin(), v_crit.end());
  // Fraction of the sampled geometries in which an impact at speed v sticks (v <= v_crit).
  auto sticks = [&](double v) {
    if (v_crit.empty()) return 1.0;
    const auto first_at_least = std::lower_bound(v_crit.begin(), v_crit.end(), v);
    return static_cast<double>(v_crit.end() - first_at_least) / static_cast<double>(v_crit.size());
  };
  Transfer t;
  t.collisions = bonded.size();
  for (std::size_t i = 0; i < bonded.size(); ++i) {
    if (bonded[i] == 0) continue;
    ++t.bonded;
    const double p = sticks(speed[i]);
    t.transferred += p;
    t.too_fast += 1 - p;
  }
  t.probability = t.transferred / static_cast<double>(t.collisions);
  return t;
}

}  // namespace maic::coating
