# The end-to-end workflows run by the built `maic` with every physics plugin, at a tiny size.
add_executable(maic_workflow_tests test_end_to_end.cpp test_kinetic_gas.cpp test_cross_scale.cpp
               test_definitions_chain.cpp test_validation.cpp test_sticking_ladder.cpp)
target_link_libraries(maic_workflow_tests PRIVATE maic_core GTest::gtest_main HDF5::HDF5)
target_include_directories(maic_workflow_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src
                           ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(maic_workflow_tests PRIVATE MAIC_EXE="$<TARGET_FILE:maic>"
                           MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(maic_workflow_tests maic maic_plugin_md maic_plugin_dem maic_plugin_impact
                 maic_plugin_coating maic_plugin_io)
# the workflows on LAMMPS (workflows/dem_lammps_*.yaml) are validated only where it is built
if(MAIC_WITH_LAMMPS)
  target_compile_definitions(maic_workflow_tests PRIVATE MAIC_HAS_LAMMPS=1)
  add_dependencies(maic_workflow_tests maic_plugin_dem_lammps)
endif()
gtest_discover_tests(maic_workflow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS workflows
                     TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# Under mpirun (issue 7): only in an MPI build.
if(MAIC_WITH_MPI)
  add_executable(maic_mpi_tests test_mpi.cpp test_mpi_ranks.cpp)
  target_link_libraries(maic_mpi_tests PRIVATE maic_core GTest::gtest_main HDF5::HDF5)
  target_include_directories(maic_mpi_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(maic_mpi_tests PRIVATE MAIC_EXE="$<TARGET_FILE:maic>"
                             MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             MAIC_TESTKIT_DIR="$<TARGET_FILE_DIR:maic_plugin_testkit>")
  add_dependencies(maic_mpi_tests maic maic_plugin_md maic_plugin_dem maic_plugin_testkit
                   maic_plugin_testmpi)
  if(MAIC_WITH_LAMMPS)
    target_compile_definitions(maic_mpi_tests PRIVATE MAIC_HAS_LAMMPS=1)
    add_dependencies(maic_mpi_tests maic_plugin_dem_lammps)
  endif()
  gtest_discover_tests(maic_mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 300
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()

# The full validation (scripts/validation.sh, ~10 min): labelled long, outside the default run.
add_test(NAME validation.full COMMAND ${PROJECT_SOURCE_DIR}/scripts/validation.sh
         ${CMAKE_CURRENT_BINARY_DIR}/validation_out)
set_tests_properties(validation.full PROPERTIES LABELS long TIMEOUT 3600
                     ENVIRONMENT "MAIC=$<TARGET_FILE:maic>;OMP_WAIT_POLICY=PASSIVE")
