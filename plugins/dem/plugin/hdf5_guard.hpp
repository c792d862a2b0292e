// The guard every block of HDF5 calls in the dem plugin holds: maic::hdf5_mutex() (the HDF5
// library is not thread-safe and the core writes results.h5 from another thread), with the
// library's own error printing off while held (its errors become maic::Error instead).
#pragma once

#include <hdf5.h>

#include <mutex>

#include "maic/hdf5_lock.hpp"

namespace maic::dem_plugin {

class Hdf5Guard {
 public:
  Hdf5Guard() : lock_(hdf5_mutex()) {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Hdf5Guard() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  Hdf5Guard(const Hdf5Guard&) = delete;
  Hdf5Guard& operator=(const Hdf5Guard&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace maic::dem_plugin
