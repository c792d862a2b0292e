// One lock for every use of the HDF5 library in the process. Debian's libhdf5 is not built
// thread-safe, and the core writes results.h5 while other node instances run on other threads:
// a plugin that writes its own HDF5 side files (dem.device's trajectories) holds this lock
// around each group of HDF5 calls, so that no two threads are ever inside the library.
#pragma once

#include <mutex>

namespace maic {

// The mutex the core's own HDF5 code holds (hdf5_store.cpp).
std::mutex& hdf5_mutex();

}  // namespace maic
