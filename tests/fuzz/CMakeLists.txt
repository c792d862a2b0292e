# libFuzzer targets (issue 16): the inputs a user or a damaged disk hands maic. Each target gets
# arbitrary bytes; a maic::Error is the expected answer to bad input, anything else (a crash, a
# sanitizer report, another exception, a hang) is a bug. Seed corpora: tests/fuzz/seeds.sh
# gathers them from the repository's workflows and data. Runs: scripts/fuzz.sh (CI: a short fixed
# time each; by hand: an hour each).
function(maic_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  target_link_libraries(fuzz_${name} PRIVATE maic_core ${ARG_LINK})
endfunction()

maic_fuzz_target(units SOURCES fuzz_units.cpp)
maic_fuzz_target(workflow SOURCES fuzz_workflow.cpp LINK yaml-cpp)
maic_fuzz_target(csv SOURCES fuzz_csv.cpp ${PROJECT_SOURCE_DIR}/plugins/io/csv.cpp
                 LINK maic::schemas fmt::fmt)
target_include_directories(fuzz_csv PRIVATE ${PROJECT_SOURCE_DIR}/plugins/io)
maic_fuzz_target(stored SOURCES fuzz_stored.cpp LINK HDF5::HDF5)
