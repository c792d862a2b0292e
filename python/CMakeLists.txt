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

# The bridge for components written in Python (python/bridge, docs/writing-plugins.md): loaded by
# the core's registry when a plugin folder holds a <library>.py; it embeds this interpreter. It
# does not link libpython: under `import maic` the interpreter is already in the process (Debian's
# python3 carries it statically, and a second copy would be a second interpreter); the `maic`
# command loads the library named here (MAIC_PYTHON_LIBRARY) first.
if(Python3_Development.Embed_FOUND)
  add_library(maic_python_bridge MODULE bridge/bridge.cpp bridge/declare.cpp bridge/run.cpp)
  target_include_directories(maic_python_bridge PRIVATE ${Python3_INCLUDE_DIRS})
  target_link_libraries(maic_python_bridge PRIVATE maic_core pybind11::headers fmt::fmt)
  set_target_properties(maic_python_bridge PROPERTIES PREFIX "" OUTPUT_NAME maic_python_bridge
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib CXX_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN")
  list(GET Python3_LIBRARIES 0 MAIC_PYTHON_LIB)
  get_filename_component(MAIC_PYTHON_LIB ${MAIC_PYTHON_LIB} REALPATH)
  get_filename_component(MAIC_PYTHON_LIB ${MAIC_PYTHON_LIB} NAME)
  target_compile_definitions(maic_core PRIVATE MAIC_PYTHON_LIBRARY="${MAIC_PYTHON_LIB}")
  install(TARGETS maic_python_bridge LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

# The components written in Python that maic ships (plugins/python/*.py), beside the C++ plugins
# of the build tree and of an installed tree.
if(Python3_Development.Embed_FOUND)
  file(GLOB MAIC_PYTHON_PLUGINS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugins/python/*.py)
  foreach(f ${MAIC_PYTHON_PLUGINS})
    cmake_path(GET f FILENAME name)
    configure_file(${f} ${CMAKE_BINARY_DIR}/plugins/${name} COPYONLY)
  endforeach()
  install(FILES ${MAIC_PYTHON_PLUGINS} DESTINATION ${CMAKE_INSTALL_LIBDIR}/maic/plugins)
endif()
