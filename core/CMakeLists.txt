configure_file(include/maic/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/maic/version.hpp @ONLY)

add_library(maic_core SHARED
  src/errors.cpp
  src/units.cpp
  src/value.cpp
  src/table.cpp
  src/params.cpp
  src/structure.cpp
  src/definitions.cpp
  src/ports.cpp
  src/hash.cpp
  src/suggest.cpp
  src/hdf5_store.cpp
  src/provenance_tables.cpp
  src/seal.cpp
  src/registry.cpp
  src/workflow.cpp
  src/resolve_params.cpp
  src/node_instances.cpp
  src/wire_inputs.cpp
  src/build_plan.cpp
  src/sampling.cpp
  src/design.cpp
  src/join_sweep.cpp
  src/tree_path.cpp
  src/graph.cpp
  src/datum_bytes.cpp
  src/cache.cpp
  src/executor.cpp
  src/execution.cpp
  src/progress.cpp
  src/invoke.cpp
  src/context.cpp
  src/validity.cpp
  src/yaml.cpp
)
add_library(maic::core ALIAS maic_core)
set_target_properties(maic_core PROPERTIES OUTPUT_NAME maic_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME core)
target_include_directories(maic_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(maic_core PUBLIC cxx_std_20)
target_link_libraries(maic_core
  PRIVATE yaml-cpp HDF5::HDF5 Boost::headers fmt::fmt PkgConfig::XXHASH ${CMAKE_DL_LIBS})
# The project's commit, for provenance (known when configured from a git checkout).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE MAIC_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
# Default plugin search locations (after --plugin-path, MAIC_PLUGIN_PATH and the workflow's own):
# the build tree's plugin dir, used only by the build tree's core (MAIC_BUILD_LIB_DIR), and the
# install dir, found at run time relative to the directory libmaic_core.so was loaded from
# (<libdir>/maic/plugins), so that any install prefix works.
set(MAIC_BUILD_LIB_DIR ${CMAKE_BINARY_DIR}/lib)
cmake_path(RELATIVE_PATH MAIC_INSTALL_PLUGIN_DIR BASE_DIRECTORY ${CMAKE_INSTALL_LIBDIR}
           OUTPUT_VARIABLE MAIC_INSTALL_PLUGIN_SUBDIR)
target_compile_definitions(maic_core PRIVATE
  MAIC_BUILD_PLUGIN_DIR="${MAIC_BUILD_PLUGIN_DIR}"
  MAIC_BUILD_LIB_DIR="${MAIC_BUILD_LIB_DIR}"
  MAIC_INSTALL_PLUGIN_SUBDIR="${MAIC_INSTALL_PLUGIN_SUBDIR}"
  MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MAIC_GIT_COMMIT="${MAIC_GIT_COMMIT}")

# The maic command. Tests use maic_cli_lib to call the commands in-process.
add_library(maic_cli_lib STATIC cli/commands.cpp cli/plugins_command.cpp cli/report_command.cpp
                             cli/run_command.cpp cli/show_command.cpp cli/workflow_check.cpp)
# `maic report` finds its program in the source tree when run from this build tree, else at
# <bindir>/../share/maic/report, found at run time from the binary's own location.
cmake_path(RELATIVE_PATH MAIC_INSTALL_REPORT_DIR BASE_DIRECTORY ${CMAKE_INSTALL_BINDIR}
           OUTPUT_VARIABLE MAIC_INSTALL_REPORT_SUBDIR)
# The report reads results.h5 through the Python module of the same build (python/): the build
# tree's <build>/python, or <libdir>/maic/python found the same way.
cmake_path(RELATIVE_PATH CMAKE_INSTALL_LIBDIR BASE_DIRECTORY ${CMAKE_INSTALL_BINDIR}
           OUTPUT_VARIABLE MAIC_INSTALL_LIB_FROM_BIN)
target_compile_definitions(maic_cli_lib PRIVATE
  MAIC_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}"
  MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MAIC_INSTALL_REPORT_SUBDIR="${MAIC_INSTALL_REPORT_SUBDIR}"
  MAIC_INSTALL_PYTHON_SUBDIR="${MAIC_INSTALL_LIB_FROM_BIN}/maic/python")
target_include_directories(maic_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(maic_cli_lib PUBLIC maic_core PRIVATE CLI11::CLI11 fmt::fmt HDF5::HDF5)
# `mpirun -np N maic run`: node instances over MPI ranks (cli/mpi_pool.hpp)
if(MAIC_WITH_MPI)
  target_sources(maic_cli_lib PRIVATE cli/mpi_pool.cpp)
  target_link_libraries(maic_cli_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(maic_cli_lib PUBLIC MAIC_WITH_MPI=1)
endif()
add_executable(maic cli/main.cpp)
target_link_libraries(maic PRIVATE maic_cli_lib)
set_target_properties(maic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set_target_properties(maic_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MAIC_BUILD_LIB_DIR})

install(TARGETS maic_core EXPORT maicTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS maic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/maic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/maic/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/maic)
