// A table written to an HDF5 file as it grows, instead of held in memory until the run ends
// (dem.device's collision_stream: the collision log of a bed too large to keep). The file holds
// one group with one 1-D chunked dataset per column (float64, int64, or UTF-8 strings), each
// with its SI unit as the attribute `unit`, and at the end the table's metadata as string
// attributes of the group and `rows`. The layout of results.h5's /nodes/<node>/<port>, so that
// h5py reads both alike: f["collisions"]["normal_velocity"][:].
//
// Written under a temporary name (FILE.part) and renamed to FILE by finish(), so a run that fails
// or is interrupted leaves no file that looks whole; the destructor removes an unfinished one.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "maic/table.hpp"

namespace maic::dem_plugin {

class TableStream {
 public:
  // Creates FILE.part with the group and the columns of `layout` (its rows are not written).
  // Throws maic::Error naming the file if it cannot.
  TableStream(std::filesystem::path file, std::string group, const Table& layout);
  ~TableStream();
  TableStream(const TableStream&) = delete;
  TableStream& operator=(const TableStream&) = delete;

  // Appends the rows of t, which has the layout's columns (name, type, unit) in its order.
  void append(const Table& t);
  // Writes the metadata and the row count, closes the file and renames it into place.
  void finish(const std::map<std::string, std::string>& meta);

  std::size_t rows() const { return rows_; }
  const std::filesystem::path& path() const { return file_; }

 private:
  void create_columns(const Table& t);
  std::filesystem::path file_, part_;
  std::string group_;
  long long fid_ = -1, gid_ = -1;  // hid_t
  std::vector<long long> sets_;    // a dataset per column
  Table layout_;                   // the columns append expects
  std::size_t rows_ = 0;
};

}  // namespace maic::dem_plugin
