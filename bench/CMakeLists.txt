# Benchmarks (not tests): see docs/performance.md
find_package(benchmark REQUIRED)

# The cache-line round trip between two cores (bench/machine/core_round_trip.cpp): printed by
# the md and dem compare scripts beside their two-thread speed-ups.
find_package(Threads REQUIRED)
add_executable(maic_core_round_trip machine/core_round_trip.cpp)
target_link_libraries(maic_core_round_trip PRIVATE Threads::Threads)
set_target_properties(maic_core_round_trip PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CMAKE_CURRENT_BINARY_DIR})

# Plugin discovery + loading: maic::Registry(dirs).load_all() over the build's plugin dirs.
# The dirs are compiled in; arguments left after Google Benchmark's own flags replace them.
add_executable(maic_bench_registry bench_registry.cpp)
target_link_libraries(maic_bench_registry PRIVATE maic_core benchmark::benchmark)
# registry.hpp is an internal header of the core; fine for a benchmark.
target_include_directories(maic_bench_registry PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(maic_bench_registry PRIVATE
  MAIC_BENCH_PLUGIN_DIRS="${MAIC_BUILD_PLUGIN_DIR}:${PROJECT_BINARY_DIR}/tests/plugins")
set_target_properties(maic_bench_registry PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CMAKE_CURRENT_BINARY_DIR})
# Measure real plugins: build the ones that exist in this configuration first.
foreach(plugin maic_plugin_io maic_plugin_testkit)
  if(TARGET ${plugin})
    add_dependencies(maic_bench_registry ${plugin})
  endif()
endforeach()

# The impact plugin: impact.guest_host on 10^6 synthetic collisions (goal: under 1 s on one core)
# and the Maugis-Dugdale radius table against the direct solve. Only when the impact engine is
# part of this build.
if(TARGET maic_impact_engine)
  add_executable(maic_bench_impact bench_impact.cpp)
  target_link_libraries(maic_bench_impact PRIVATE maic_impact_engine maic_core benchmark::benchmark
                        ${CMAKE_DL_LIBS})
  set_target_properties(maic_bench_impact PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CMAKE_CURRENT_BINARY_DIR})
  if(TARGET maic_plugin_impact)
    target_compile_definitions(maic_bench_impact PRIVATE
      MAIC_IMPACT_PLUGIN="$<TARGET_FILE:maic_plugin_impact>")
    add_dependencies(maic_bench_impact maic_plugin_impact)
  endif()
endif()
add_subdirectory(md)
add_subdirectory(dem)
add_subdirectory(dem_lammps)
