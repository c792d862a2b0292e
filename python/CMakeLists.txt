# The Python module `maic` (docs/python.md): the package python/maic/*.py around the extension
# _maic (python/src, pybind11), laid out in the build tree as <build>/python/maic, so that
# PYTHONPATH=<build>/python imports it without installing. The extension links the core and the
# command line's library: maic.run and maic.validate take the code path of `maic run` and
# `maic validate`, and maic.Results reads results.h5 with the reader of `maic show`.
set(MAIC_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the build tree's Python folder")
# NO_EXTRAS: no link-time optimisation (each link took 40 s instead of 1 s, for bindings that only
# convert data) and no strip (a debugger sees the bindings).
pybind11_add_module(maic_python MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/workflows.cpp src/results.cpp src/plugins.cpp)
target_link_libraries(maic_python PRIVATE maic_cli_lib fmt::fmt)
# Installed at <libdir>/maic/python/maic: libmaic_core.so is three folders up.
set_target_properties(maic_python PROPERTIES OUTPUT_NAME _maic
  LIBRARY_OUTPUT_DIRECTORY ${MAIC_PYTHON_DIR}/maic INSTALL_RPATH "$ORIGIN/../../..")

# The pure-Python part, copied beside the extension (CMake copies again when a file changes).
file(GLOB MAIC_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/maic/*.py)
foreach(f ${MAIC_PYTHON_SOURCES})
  cmake_path(GET f FILENAME name)
  configure_file(${f} ${MAIC_PYTHON_DIR}/maic/${name} COPYONLY)
endforeach()

set(MAIC_INSTALL_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/maic/python)
install(TARGETS maic_python LIBRARY DESTINATION ${MAIC_INSTALL_PYTHON_DIR}/maic)
install(FILES ${MAIC_PYTHON_SOURCES} DESTINATION ${MAIC_INSTALL_PYTHON_DIR}/maic)
