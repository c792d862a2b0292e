cmake_minimum_required(VERSION 3.25)
project(maic VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Multiscale prediction of dry particle coating (MAIC)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MAIC_WITH_OPENMP "Use OpenMP threads inside engines" ON)
option(MAIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MAIC_BUILD_BENCH "Build the micro-benchmarks in bench/" ON)

include(GNUInstallDirs)
# One directory for every in-tree plugin module, so the build tree works without install.
set(MAIC_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(MAIC_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/maic/plugins)
set(MAIC_INSTALL_REPORT_DIR ${CMAKE_INSTALL_DATADIR}/maic/report)  # `maic report`'s program

add_compile_options(-Wall -Wextra)

# Issue 16: a build under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test_sanitizers.sh
# runs the core's tests in it), and libFuzzer targets (tests/fuzz/, clang only). Either
# instruments everything the build compiles; the Debian libraries (yaml-cpp, HDF5) are not.
option(MAIC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MAIC_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(MAIC_SANITIZE OR MAIC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MAIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MAIC_FUZZ needs clang (CXX=clang++-14; apt-get install clang-14 "
                        "libfuzzer-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback in the code under test
endif()

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
# MPI (Debian's libopenmpi-dev): `mpirun -np N maic run` spreads node instances over ranks. On
# by default when MPI is found; without it maic runs on one machine as before.
find_package(MPI COMPONENTS CXX QUIET)
option(MAIC_WITH_MPI "Run workflows across MPI ranks (mpirun -np N maic run)" ${MPI_CXX_FOUND})
if(MAIC_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MAIC_WITH_MPI is ON but no MPI was found (apt-get install libopenmpi-dev)")
endif()
message(STATUS "maic: MPI ${MAIC_WITH_MPI}")
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
if(MAIC_WITH_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
# The Python module `maic` (python/, issue 20): Debian's pybind11-dev and python3-dev. On by
# default when both are found; without them everything else builds as before. Built for Debian's
# /usr/bin/python3 (the one scripts/setup.sh installs it for) unless Python3_EXECUTABLE says,
# since a python3 earlier on PATH (pyenv, a venv) has no numpy or no headers as often as not.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
# The embedding library too, for components written in Python (python/bridge): optional.
find_package(Python3 COMPONENTS Development.Embed QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(MAIC_PYTHON_FOUND ON)
else()
  set(MAIC_PYTHON_FOUND OFF)
endif()
option(MAIC_WITH_PYTHON "Build the Python module maic (pybind11)" ${MAIC_PYTHON_FOUND})
if(MAIC_WITH_PYTHON AND NOT MAIC_PYTHON_FOUND)
  message(FATAL_ERROR "MAIC_WITH_PYTHON is ON but pybind11 or the Python headers were not found "
                      "(apt-get install pybind11-dev python3-dev)")
endif()
message(STATUS "maic: Python module ${MAIC_WITH_PYTHON}")

# LAMMPS's library (Debian's liblammps-dev, 29 Sep 2021 update 2, built with Open MPI): the
# plugin dem_lammps runs the device on it, one simulation over MPI ranks (issue 19). On by
# default when found with MPI; without it everything else builds as before.
find_package(LAMMPS CONFIG QUIET)
if(LAMMPS_FOUND AND MAIC_WITH_MPI)
  set(MAIC_LAMMPS_FOUND ON)
else()
  set(MAIC_LAMMPS_FOUND OFF)
endif()
option(MAIC_WITH_LAMMPS "Build dem_lammps, the device on LAMMPS's library" ${MAIC_LAMMPS_FOUND})
if(MAIC_WITH_LAMMPS AND NOT MAIC_LAMMPS_FOUND)
  message(FATAL_ERROR "MAIC_WITH_LAMMPS is ON but LAMMPS's library or MPI was not found "
                      "(apt-get install liblammps-dev libopenmpi-dev)")
endif()
message(STATUS "maic: LAMMPS backend ${MAIC_WITH_LAMMPS}")

include(cmake/MaicPlugin.cmake)
include(cmake/MaicPhysicsPlugin.cmake)

add_subdirectory(core)
add_subdirectory(schemas)
add_subdirectory(libs)
add_subdirectory(plugins)
add_subdirectory(report)
if(MAIC_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(MAIC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MAIC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MAIC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The CMake package a plugin author finds with find_package(maic).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/maicConfig.cmake.in
  ${CMAKE_BINARY_DIR}/maicConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/maic
  PATH_VARS MAIC_INSTALL_PLUGIN_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/maicConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/maicConfig.cmake ${CMAKE_BINARY_DIR}/maicConfigVersion.cmake
              cmake/MaicPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/maic)
install(EXPORT maicTargets NAMESPACE maic:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/maic)
