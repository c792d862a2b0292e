# Discrete element model of the MAIC device with magnetic dipoles (thesis sections 4.2-4.4).
# The plugin layer is a library of its own (maic_dem_layer): dem_lammps reuses its parameters,
# run loop and tables.
maic_physics_plugin(dem OPENMP SHARED_LAYER ENGINE_LINK Eigen3::Eigen
                    PLUGIN_LINK HDF5::HDF5 PkgConfig::XXHASH)
# sqrt without the errno branch, so that the dipole pair loop vectorises (IEEE results unchanged)
if(TARGET maic_dem_engine)
  target_compile_options(maic_dem_engine PRIVATE -fno-math-errno)
endif()
# (PLUGIN_LINK: the trajectory writer, plugin/trajectory.cpp, uses HDF5 directly, under the
# core's HDF5 lock; the checkpoint's checksum, plugin/run_state.cpp, is xxHash)
