# The dem engine alone (no framework), and its components through maic::invoke and the
# maic command. See cmake/MaicPluginTests.cmake.
maic_plugin_test_suites(dem)
# the trajectory test reads the HDF5 file the plugin writes
target_link_libraries(maic_dem_plugin_tests PRIVATE HDF5::HDF5)
# the streamed log's consumer test runs io.write_csv through maic
add_dependencies(maic_dem_plugin_tests maic_plugin_io)

# scripts/dem_video_speeds.py (the video's way of measuring the magnets' speeds, thesis
# sec. 4.3.5) on a synthetic trajectory whose chord speeds are known; Debian's Python has h5py.
find_program(MAIC_DEM_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MAIC_DEM_TEST_PYTHON)
  add_test(NAME dem.video_speeds
           COMMAND ${MAIC_DEM_TEST_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/test_video_speeds.py
                   ${PROJECT_SOURCE_DIR}/scripts/dem_video_speeds.py
                   ${CMAKE_CURRENT_BINARY_DIR}/video_speeds)
  set_tests_properties(dem.video_speeds PROPERTIES LABELS dem TIMEOUT 60)
endif()
