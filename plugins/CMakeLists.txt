# Each plugin folder builds one MODULE library (and its engine library, for physics plugins).
foreach(dir io impact md dem coating uq)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The device on LAMMPS's library (issue 19): only with it.
if(MAIC_WITH_LAMMPS)
  add_subdirectory(dem_lammps)
endif()
