# The shared sphere-contact library alone.
file(GLOB contact_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(maic_contact_tests ${contact_tests})
target_link_libraries(maic_contact_tests PRIVATE maic::contact GTest::gtest_main)
gtest_discover_tests(maic_contact_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS contact)
