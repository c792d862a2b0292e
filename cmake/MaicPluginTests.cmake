# maic_plugin_test_suites(<plugin>)
# The two test executables of a physics plugin folder tests/<plugin>/:
#  - maic_<plugin>_engine_tests from test_engine_*.cpp, linking the engine library only (the
#    engine must be testable without the framework);
#  - maic_<plugin>_plugin_tests from test_plugin_*.cpp, linking the core, with the module path
#    (MAIC_<PLUGIN>_PLUGIN), MAIC_SOURCE_DIR and MAIC_EXE defined.
# Both carry the label <plugin>. OpenMP threads wait passively: on a 2-core machine under
# `ctest -j`, spinning threads made a 10 s suite take 15 minutes.
function(maic_plugin_test_suites plugin)
  string(TOUPPER ${plugin} upper)
  set(props LABELS ${plugin} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_engine_*.cpp)
  if(engine_tests AND TARGET maic_${plugin}_engine)
    add_executable(maic_${plugin}_engine_tests ${engine_tests})
    target_link_libraries(maic_${plugin}_engine_tests PRIVATE maic_${plugin}_engine GTest::gtest_main)
    gtest_discover_tests(maic_${plugin}_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
  endif()
  file(GLOB plugin_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_*.cpp)
  if(plugin_tests AND TARGET maic_plugin_${plugin})
    add_executable(maic_${plugin}_plugin_tests ${plugin_tests})
    target_link_libraries(maic_${plugin}_plugin_tests PRIVATE maic::core GTest::gtest_main
                          ${CMAKE_DL_LIBS})
    target_include_directories(maic_${plugin}_plugin_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(maic_${plugin}_plugin_tests PRIVATE
      MAIC_${upper}_PLUGIN="$<TARGET_FILE:maic_plugin_${plugin}>"
      MAIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      MAIC_EXE="$<TARGET_FILE:maic>")
    add_dependencies(maic_${plugin}_plugin_tests maic_plugin_${plugin} maic)
    gtest_discover_tests(maic_${plugin}_plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
  endif()
endfunction()
