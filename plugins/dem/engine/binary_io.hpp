// Raw binary reading and writing of checkpoints (System::save, GranularStateAverage::save, the
// dem.device run state): trivially copyable values and vectors of them, length-prefixed. The
// files are for restarting on the same build and machine (native byte order and layout).
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace maic::dem::bin {

template <class T>
inline void write_pod(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
inline void read_pod(std::istream& is, T& v) {
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!is) throw std::runtime_error("dem: truncated checkpoint");
}
template <class T>
inline void write_vec(std::ostream& os, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  write_pod(os, n);
  if (n)
    os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
inline void read_vec(std::istream& is, std::vector<T>& v) {
  std::uint64_t n = 0;
  read_pod(is, n);
  if (n > (std::uint64_t{1} << 34) / sizeof(T)) throw std::runtime_error("dem: corrupt checkpoint");
  v.resize(n);
  if (n) is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!is) throw std::runtime_error("dem: truncated checkpoint");
}
inline void write_str(std::ostream& os, const std::string& s) {
  const std::uint64_t n = s.size();
  write_pod(os, n);
  os.write(s.data(), static_cast<std::streamsize>(n));
}
inline void read_str(std::istream& is, std::string& s) {
  std::uint64_t n = 0;
  read_pod(is, n);
  if (n > (std::uint64_t{1} << 30)) throw std::runtime_error("dem: corrupt checkpoint");
  s.resize(n);
  is.read(s.data(), static_cast<std::streamsize>(n));
  if (!is) throw std::runtime_error("dem: truncated checkpoint");
}

}  // namespace maic::dem::bin
