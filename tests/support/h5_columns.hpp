// Reading back a table that a plugin streamed to an HDF5 side file (one 1-D dataset per column
// with a `unit` attribute; dem.device's collision_stream), for the tests that compare it with
// the table of the same run held in memory.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "maic/table.hpp"

namespace maic_test {

// The column of the file's group named as `like`, of its type, as the table would hold it.
inline maic::Column read_column(hid_t file, const std::string& group, const maic::Column& like) {
  const std::string path = "/" + group + "/" + like.name();
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  const hid_t space = H5Dget_space(set);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  H5Sclose(space);
  maic::Column::Data data;
  if (like.type() == maic::ColumnType::Float64) {
    std::vector<double> v(n);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    data = v;
  } else if (like.type() == maic::ColumnType::Int64) {
    std::vector<std::int64_t> v(n);
    H5Dread(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    data = v;
  } else {
    const hid_t type = H5Dget_type(set);
    std::vector<char*> raw(n);
    H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
    std::vector<std::string> v(raw.begin(), raw.end());
    const hid_t all = H5Dget_space(set);
    H5Dvlen_reclaim(type, all, H5P_DEFAULT, raw.data());
    H5Sclose(all);
    H5Tclose(type);
    data = v;
  }
  char unit[64] = {};
  const hid_t a = H5Aopen(set, "unit", H5P_DEFAULT);
  const hid_t at = H5Aget_type(a);
  char* u = nullptr;
  H5Aread(a, at, &u);
  std::snprintf(unit, sizeof unit, "%s", u ? u : "");
  H5free_memory(u);
  H5Tclose(at);
  H5Aclose(a);
  H5Dclose(set);
  return maic::Column(like.name(), unit, std::move(data));
}

// Every column of `want` is in the file's group, with its unit, bit for bit and in order.
inline void expect_file_holds(const std::filesystem::path& file, const std::string& group,
                              const maic::Table& want) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  for (const maic::Column& c : want.columns()) {
    const maic::Column got = read_column(f, group, c);
    EXPECT_EQ(got.unit(), c.unit()) << c.name();
    if (c.type() == maic::ColumnType::Float64) {  // bit for bit
      const auto &a = std::get<std::vector<double>>(c.data()),
                 &b = std::get<std::vector<double>>(got.data());
      EXPECT_TRUE(a.size() == b.size() &&
                  std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0)
          << c.name();
    } else {
      EXPECT_TRUE(got.data() == c.data()) << c.name();
    }
  }
  H5Fclose(f);
}

}  // namespace maic_test
