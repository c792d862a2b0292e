include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/MaicPluginTests.cmake)

# Plugins built only for the tests: they exercise the framework, they are not physics.
add_subdirectory(plugins)

# Every tests/core/test_*.cpp goes into one executable.
file(GLOB MAIC_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
add_executable(maic_core_tests ${MAIC_CORE_TEST_SOURCES})
target_link_libraries(maic_core_tests PRIVATE maic_cli_lib maic_core GTest::gtest_main
                      HDF5::HDF5 fmt::fmt yaml-cpp maic::schemas)
target_include_directories(maic_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(maic_core_tests PRIVATE
  MAIC_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins"
  MAIC_BUILD_PLUGIN_DIR="${MAIC_BUILD_PLUGIN_DIR}"
  MAIC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MAIC_BINARY_DIR="${PROJECT_BINARY_DIR}"
  MAIC_EXE="$<TARGET_FILE:maic>")
add_dependencies(maic_core_tests maic)
gtest_discover_tests(maic_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Per-plugin test folders (tests/<plugin>/CMakeLists.txt) join as they appear.
foreach(dir contact io template impact md dem dem_lammps coating uq workflows report python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Every shell script parses, including the ones only benchmarks and people run.
add_test(NAME repo.shell_syntax
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_shell_syntax.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.shell_syntax PROPERTIES LABELS core TIMEOUT 60)
