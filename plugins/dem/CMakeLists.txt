# Discrete element model of the MAIC device with magnetic dipoles (thesis sections 4.2-4.4).
maic_physics_plugin(dem OPENMP ENGINE_LINK Eigen3::Eigen)
# sqrt without the errno branch, so that the dipole pair loop vectorises (IEEE results unchanged)
if(TARGET maic_dem_engine)
  target_compile_options(maic_dem_engine PRIVATE -fno-math-errno)
endif()
# the trajectory writer (plugin/trajectory.cpp) uses HDF5 directly, under the core's HDF5 lock
if(TARGET maic_plugin_dem)
  target_link_libraries(maic_plugin_dem PRIVATE HDF5::HDF5)
  # the checkpoint's checksum (plugin/run_state.cpp)
  target_link_libraries(maic_plugin_dem PRIVATE PkgConfig::XXHASH)
endif()
