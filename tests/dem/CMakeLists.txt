# The dem engine alone (no framework), and its components through maic::invoke and the
# maic command. See cmake/MaicPluginTests.cmake.
maic_plugin_test_suites(dem)
# the trajectory test reads the HDF5 file the plugin writes
target_link_libraries(maic_dem_plugin_tests PRIVATE HDF5::HDF5)
