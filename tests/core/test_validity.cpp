// Validity ranges in table metadata (maic/validity.hpp): they survive the round trip through the
// meta text exactly, count the values outside on either side with the farthest factor, and say
// nothing when all values are inside.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "maic/errors.hpp"
#include "maic/validity.hpp"

namespace {

TEST(Validity, RangeRoundTripsThroughTheTableMeta) {
  maic::Table t;
  const maic::ValidRange r{0.1 + 0.2, std::numeric_limits<double>::infinity(), "m/s",
                           "sampled by the MD; slower impacts stick"};
  maic::set_valid_range(t, "impact_velocity", r);
  const auto back = maic::valid_range(t, "impact_velocity");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->lo, r.lo);  // %.17g: the same double
  EXPECT_TRUE(std::isinf(back->hi));
  EXPECT_EQ(back->unit, "m/s");
  EXPECT_EQ(back->why, r.why);
  EXPECT_FALSE(maic::valid_range(t, "diameter").has_value());
  t.meta["valid_range:bad"] = "fast; nonsense";
  EXPECT_THROW(maic::valid_range(t, "bad"), maic::Error);
}

TEST(Validity, CountsBothSidesWithTheFarthestFactor) {
  const maic::ValidRange r{1.0, 10.0, "m", "inside"};
  const std::vector<double> x = {0.25, 0.5, 1.0, 5.0, 10.0, 30.0, std::nan("")};
  const maic::OutOfRange o = maic::count_out_of_range(r, x);
  EXPECT_EQ(o.total, 6u);  // the NaN is not a value
  EXPECT_EQ(o.below, 2u);
  EXPECT_EQ(o.above, 1u);
  EXPECT_DOUBLE_EQ(o.worst_below, 4.0);
  EXPECT_DOUBLE_EQ(o.worst_above, 3.0);
  EXPECT_EQ(maic::out_of_range_message("radii", o, r),
            "3 of 6 radii outside the valid range [1, 10] m (inside); farthest 3x above, 4x below");
  const std::vector<double> inside = {1.0, 2.0};
  EXPECT_EQ(maic::out_of_range_message("radii", maic::count_out_of_range(r, inside), r), "");
}

}  // namespace

namespace {

// A sweep's instances join into one table whose ranges are the union of theirs.
TEST(Validity, JoinedTablesTakeTheUnionOfTheirRanges) {
  maic::Table a, b;
  a.add("x", "m", std::vector<double>{1.0});
  b.add("x", "m", std::vector<double>{2.0});
  maic::set_valid_range(a, "speed", {0.0, 400.0, "m/s", "run A"});
  maic::set_valid_range(b, "speed", {0.0, 650.0, "m/s", "run B"});
  maic::set_valid_range(b, "size", {1e-9, 2e-9, "m", "only B"});
  const maic::Table j = maic::concatenate({a, b});
  EXPECT_EQ(maic::valid_range(j, "speed")->hi, 650.0);
  EXPECT_EQ(maic::valid_range(j, "speed")->lo, 0.0);
  EXPECT_EQ(maic::valid_range(j, "size")->hi, 2e-9);
}

}  // namespace
