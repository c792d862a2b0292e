# dem.lammps's engine (issue 19): the mapping of the contact law, and runs on LAMMPS's library,
# on one rank (gtest as usual) and on two (the same executable under mpirun). Only with
# MAIC_WITH_LAMMPS.
if(NOT TARGET maic_dem_lammps_engine)
  return()
endif()
add_executable(maic_dem_lammps_engine_tests test_engine_coeffs.cpp test_engine_rebound.cpp
                                            test_engine_magnets.cpp test_engine_bed.cpp mpi_main.cpp)
target_link_libraries(maic_dem_lammps_engine_tests PRIVATE maic_dem_lammps_engine GTest::gtest)
gtest_discover_tests(maic_dem_lammps_engine_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS dem_lammps TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# The component through the module, against dem.device's (both dlopened, as maic does).
if(TARGET maic_plugin_dem_lammps)
  add_executable(maic_dem_lammps_plugin_tests test_plugin_dem_lammps.cpp)
  target_link_libraries(maic_dem_lammps_plugin_tests PRIVATE maic::core GTest::gtest_main
                        ${CMAKE_DL_LIBS} HDF5::HDF5)
  # the streamed collision log is read back with tests/support/h5_columns.hpp
  target_include_directories(maic_dem_lammps_plugin_tests PRIVATE
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(maic_dem_lammps_plugin_tests PRIVATE
    MAIC_DEM_LAMMPS_PLUGIN="$<TARGET_FILE:maic_plugin_dem_lammps>"
    MAIC_DEM_PLUGIN="$<TARGET_FILE:maic_plugin_dem>")
  add_dependencies(maic_dem_lammps_plugin_tests maic_plugin_dem_lammps maic_plugin_dem)
  gtest_discover_tests(maic_dem_lammps_plugin_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS dem_lammps TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()
# The same tests on two ranks: LAMMPS splits the box between them, the contacts cross ranks.
find_program(MAIC_MPIEXEC NAMES mpirun mpiexec)
if(MAIC_MPIEXEC)
  add_test(NAME dem_lammps.two_ranks
           COMMAND ${MAIC_MPIEXEC} --allow-run-as-root --oversubscribe -np 2
                   $<TARGET_FILE:maic_dem_lammps_engine_tests> --gtest_filter=LammpsRebound.*:LammpsMagnets.*:LammpsBed.*)
  set_tests_properties(dem_lammps.two_ranks PROPERTIES LABELS "dem_lammps;mpi" TIMEOUT 300
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
# A LAMMPS error ends the process; what the user sees must name LAMMPS's message and command.
add_executable(maic_dem_lammps_error_probe lammps_error_probe.cpp)
target_link_libraries(maic_dem_lammps_error_probe PRIVATE maic_dem_lammps_engine)
add_test(NAME dem_lammps.error_is_reported COMMAND maic_dem_lammps_error_probe)
set_tests_properties(dem_lammps.error_is_reported PROPERTIES LABELS dem_lammps TIMEOUT 60
  PASS_REGULAR_EXPRESSION "dem.lammps: LAMMPS stopped the run: ERROR: Unknown command[^\n]*\n  LAMMPS command: bogus_command 1 2 3")
