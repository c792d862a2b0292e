// Metadata that crosses plugins (schemas/meta.hpp) keeps every digit: written by set_quantity
// and read back by quantity, a value is the same double (dem.device used to write host_radius
// with 6 significant digits, which coating parsed back); a unit in the text is converted; an
// absent key is NaN and a malformed one an error naming the input and the key.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "maic/errors.hpp"
#include "maic/format.hpp"
#include "maic/schemas/meta.hpp"

namespace meta = maic::schemas::meta;
using maic::Table;

TEST(CrossPluginMeta, ValuesReadBackToTheSameDouble) {
  Table t;
  for (double x : {0.1, 1.0 / 3.0, 1.2345678901234567e-4, 6.02214076e23, 5e-324,
                   std::numeric_limits<double>::max()}) {
    meta::set_quantity(t, meta::kHostRadius, x, maic::dim::length);
    EXPECT_EQ(meta::quantity(t, meta::kHostRadius, maic::dim::length, "collisions"), x)
        << t.meta.at(meta::kHostRadius);
  }
  meta::set_quantity(t, meta::kWindowDuration, 0.05, maic::dim::time);
  EXPECT_EQ(t.meta.at(meta::kWindowDuration), "0.05 s");  // the shortest text, with its unit
  t.meta["host_radius"] = "100 um";                       // a person's text is converted
  EXPECT_DOUBLE_EQ(meta::quantity(t, meta::kHostRadius, maic::dim::length, "collisions"), 1e-4);
  EXPECT_TRUE(std::isnan(meta::quantity(t, "absent", maic::dim::length, "collisions")));
  t.meta["host_radius"] = "100 s";
  try {
    meta::quantity(t, meta::kHostRadius, maic::dim::length, "collisions");
    ADD_FAILURE() << "a time read as a length";
  } catch (const maic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("input 'collisions': meta host_radius = '100 s'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(meta::count_key("magnet"), "count_magnet");
}

TEST(CrossPluginMeta, TheFormattersAgreeWithPrintf) {
  EXPECT_EQ(maic::format_g(0.216207301), "0.216207");
  EXPECT_EQ(maic::format_short(1234.5678), "1235");
  EXPECT_EQ(maic::format_g(1e-9), "1e-09");
  EXPECT_EQ(maic::format_exact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(maic::format_g(std::numeric_limits<double>::infinity()), "inf");
}
