# Test-only plugin libraries, built outside the default search path so that only the tests
# that ask for them see them.
set(TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR})
maic_add_plugin(testkit SOURCES testkit.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} NO_INSTALL)
# testkit's record file (Library::record_files), next to the module as the real plugins' is.
configure_file(testkit_materials.yaml ${TEST_PLUGIN_DIR}/testkit/materials.yaml COPYONLY)

# Libraries the loader must refuse, each with a clear reason.
maic_add_plugin(bad_abi SOURCES bad_abi.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/broken NO_INSTALL)
maic_add_plugin(no_entry SOURCES no_entry.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/broken NO_INSTALL)
maic_add_plugin(baddefault SOURCES bad_default.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/broken NO_INSTALL)

# One library name in two directories: search order decides which is used.
foreach(copy A B)
  add_library(test_plugin_dup_${copy} MODULE dup.cpp)
  target_link_libraries(test_plugin_dup_${copy} PRIVATE maic::core)
  target_compile_definitions(test_plugin_dup_${copy} PRIVATE DUP_VERSION="${copy}")
  set_target_properties(test_plugin_dup_${copy} PROPERTIES PREFIX "" OUTPUT_NAME dup
                        LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/dup_${copy})
endforeach()

# An MPI-parallel component (Component::mpi_parallel) for the core's MPI tests: only with MPI.
if(MAIC_WITH_MPI)
  maic_add_plugin(testmpi SOURCES testmpi.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} NO_INSTALL)
  target_link_libraries(maic_plugin_testmpi PRIVATE MPI::MPI_CXX)
endif()
