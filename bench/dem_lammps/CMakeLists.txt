# dem_lammps at scale (issue 19 part 5): scale.sh runs maic_bench_dem_lammps side by side.
if(TARGET maic_dem_lammps_engine)
  add_executable(maic_bench_dem_lammps scale_bench.cpp)
  target_link_libraries(maic_bench_dem_lammps PRIVATE maic_dem_lammps_engine)
  set_target_properties(maic_bench_dem_lammps PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_CURRENT_BINARY_DIR})
endif()
