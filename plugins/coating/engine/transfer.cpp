#include "engine/transfer.hpp"

#include <stdexcept>

namespace maic::coating {

Transfer transfer_probability(const std::vector<std::int64_t>& bonded,
                              const std::vector<double>& speed, double v_crit) {
  if (bonded.size() != speed.size())
    throw std::invalid_argument("transfer_probability: bonded and speed differ in length");
  if (bonded.empty()) throw std::domain_error("transfer_probability: no collisions");
  if (!(v_crit > 0)) throw std::invalid_argument("transfer_probability: v_crit must be > 0");
  Transfer t;
  t.collisions = bonded.size();
  for (std::size_t i = 0; i < bonded.size(); ++i) {
    if (bonded[i] == 0) continue;
    ++t.bonded;
    if (speed[i] > v_crit)
      ++t.too_fast;
    else
      ++t.transferred;
  }
  t.probability = static_cast<double>(t.transferred) / static_cast<double>(t.collisions);
  return t;
}

}  // namespace maic::coating
