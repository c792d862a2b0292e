// Datums as bytes, for sending node inputs and outputs between MPI ranks (mpi_pool.cpp) and for
// the cache's entries (cache.cpp). The encoding is exact (doubles bit for bit, strings and
// metadata verbatim) and for a reader of the same architecture: native byte order,
// length-prefixed. The reader checks every count against the bytes left and throws Error on
// data that ends early; it does not detect changed bytes (the cache checksums its entries).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hdf5_store.hpp"

namespace maic::bytes {

class Writer {
 public:
  void u64(std::uint64_t v);
  void f64(double v);
  void str(const std::string& s);
  void datum(const Datum& d);
  void datums(const h5::DatumMap& m);
  void strings(const std::vector<std::string>& v);
  const std::string& data() const { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& data) : data_(data) {}
  std::uint64_t u64();
  double f64();
  std::string str();
  Datum datum();
  h5::DatumMap datums();
  std::vector<std::string> strings();

 private:
  void take(void* p, std::size_t n);
  const std::string& data_;
  std::size_t at_ = 0;
};

}  // namespace maic::bytes
