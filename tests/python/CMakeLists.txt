# The Python module maic (python/, docs/python.md): unittest suites run with the interpreter the
# module was built for, importing it from the build tree. Each takes a few seconds.
if(NOT MAIC_WITH_PYTHON)
  return()
endif()
foreach(suite run errors interrupt report components layout)
  add_test(NAME python.${suite}
           COMMAND ${Python3_EXECUTABLE} -B -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${suite} PROPERTIES LABELS python TIMEOUT 60 ENVIRONMENT
    "PYTHONPATH=${MAIC_PYTHON_DIR};MAIC_EXE=$<TARGET_FILE:maic>;MAIC_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/scratch/${suite};OMP_WAIT_POLICY=PASSIVE;MAIC_TEST_PLUGINS=$<TARGET_FILE_DIR:maic_plugin_testkit>")
endforeach()
