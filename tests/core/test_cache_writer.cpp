// Issue 18 part 4: cache entries are written by a thread of the cache (Cache::store_later), off
// the executor's critical path. What must not change: every queued entry reaches the disk by
// drain(), an entry is found while it waits, and an entry that cannot be written is a reported
// failure naming its key, never a silent loss.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cache.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using maic::Cache;
using maic::Scalar;
using maic::Table;
using maic::test::ScratchDir;

namespace {

// A key of the form the executor makes (32 hex digits): the entry's folder is its first two.
std::string key_of(int i) {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%02x%030d", i % 256, i);
  return buf;
}

maic::h5::DatumMap entry_of(int i) {
  Table t;
  t.add("x", "m", std::vector<double>{1.0 * i, 2.0 * i});
  return {{"energy", Scalar{0.5 * i, "J"}}, {"table", t}};
}

}  // namespace

// A queue bound of a few entries' size, so store_later also waits for the writer.
TEST(CacheWriter, EveryQueuedEntryIsOnDiskAfterDrainAndFoundWhileQueued) {
  ScratchDir d;
  const int n = 600;
  {
    Cache c(d.path() / "cache", 1000);
    for (int i = 0; i < n; ++i) {
      c.store_later(key_of(i), entry_of(i));
      const auto got = c.load(key_of(i));  // queued or written: the same outputs either way
      ASSERT_TRUE(got.has_value()) << i;
      EXPECT_EQ(std::get<Scalar>(got->at("energy")).value, 0.5 * i);
    }
    EXPECT_TRUE(c.drain().empty());
    for (int i = 0; i < n; ++i) ASSERT_TRUE(fs::exists(c.entry_path(key_of(i)))) << i;
  }
  Cache fresh(d.path() / "cache");  // nothing queued here: what load finds is on disk
  for (int i = 0; i < n; i += 37) {
    const auto got = fresh.load(key_of(i));
    ASSERT_TRUE(got.has_value()) << i;
    EXPECT_EQ(std::get<Table>(got->at("table")).f64("x")[1], 2.0 * i);
  }
}

TEST(CacheWriter, AnEntryThatCannotBeWrittenIsReportedWithItsKey) {
  ScratchDir d;
  const fs::path blocker = d.path() / "not-a-folder";
  std::ofstream(blocker) << "x";  // the cache's folder is a file: no entry can be made
  Cache c(blocker / "cache");
  c.store_later(key_of(7), entry_of(7));
  c.store_later(key_of(8), entry_of(8));
  const auto failed = c.drain();
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[0].first, key_of(7));
  EXPECT_EQ(failed[1].first, key_of(8));
  EXPECT_FALSE(failed[0].second.empty());
  EXPECT_FALSE(c.load(key_of(7)).has_value());  // written nowhere, and no longer queued
  EXPECT_TRUE(c.drain().empty());               // reported once
}
