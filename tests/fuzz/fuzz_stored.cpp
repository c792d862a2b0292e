// What maic reads back from disk: a cache entry's payload (core/src/datum_bytes.hpp, reached
// only after its checksum matched, but decoded defensively) and a results file (seal.hpp, then
// HDF5). Any bytes: data or a maic::Error. The first byte picks the reader so that one corpus
// serves both.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "datum_bytes.hpp"
#include "hdf5_store.hpp"
#include "maic/errors.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      maic::bytes::Reader r(rest);
      r.datums();
    } else {
      maic::h5::read_nodes(maic::fuzz::write_scratch("results.h5", rest.data(), rest.size()));
    }
  } catch (const maic::Error&) {
  }
  return 0;
}
