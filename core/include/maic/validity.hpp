// Validity ranges that travel with the data (issue 8). A producer states, in a table's
// metadata, the range in which a quantity's values hold: the impact speeds an MD study sampled,
// the contact radii within which a small-strain contact theory applies. A consumer that uses
// values of that quantity counts how many fall outside and by how much, and reports it as a
// warning of its node (printed and recorded in the provenance):
//   "coating.alonso_quality: 1 of 1 guest diameters are outside the range the MD sampled
//    (diameter 1.93e-09 to 3.2e-09 m: v_crit of LJ particles of those sizes); worst 62x above"
// The core only stores and counts; what a range means is the producer's (its `why`).
//
// Storage: table meta "valid_range:<quantity>" = "<lo> <hi> <unit>; <why>", numbers in SI
// (%.17g), lo may be -inf and hi inf.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "maic/table.hpp"

namespace maic {

struct ValidRange {
  double lo = 0, hi = 0;  // SI
  std::string unit;       // SI unit text, e.g. "m/s"
  std::string why;        // what holds inside, e.g. "v_crit bracketed by the MD runs"
};

void set_valid_range(Table& t, std::string_view quantity, const ValidRange& r);
// std::nullopt when the table states no range for the quantity; maic::Error when malformed.
std::optional<ValidRange> valid_range(const Table& t, std::string_view quantity);

struct OutOfRange {
  std::size_t below = 0, above = 0, total = 0;
  double worst_below = 1, worst_above = 1;  // lo / x and x / hi of the farthest value (>= 1)
  std::size_t outside() const { return below + above; }
};
OutOfRange count_out_of_range(const ValidRange& r, std::span<const double> values);

// "<outside> of <total> <what> are outside <range text> (<why>); worst <f>x above" or "" when
// none is outside. `what`: "collisions' normal_velocity", "guest diameters".
std::string out_of_range_message(std::string_view what, const OutOfRange& o, const ValidRange& r);

// "[lo, hi] unit" for messages.
std::string range_text(const ValidRange& r);

}  // namespace maic
