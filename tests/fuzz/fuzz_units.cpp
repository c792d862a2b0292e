// The unit and number parser (core units): every quantity in a workflow, a CSV header and a
// materials file goes through it. Bad text must be a maic::Error; a parsed value must be finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "maic/errors.hpp"
#include "maic/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  double x = 0;
  bool out_of_range = false;
  if (maic::parse_decimal(text, x, &out_of_range) && !out_of_range && !std::isfinite(x))
    std::abort();  // parse_decimal promises finite numbers unless it reports a range error
  try {
    const maic::Quantity q = maic::parse_quantity(text);
    if (!std::isfinite(q.value)) std::abort();
  } catch (const maic::Error&) {
  }
  try {
    maic::parse_unit(text);
  } catch (const maic::Error&) {
  }
  try {
    maic::same_unit(text, "m/s");
  } catch (const maic::Error&) {
  }
  return 0;
}
