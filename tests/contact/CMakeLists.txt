# The shared sphere-contact library alone.
add_executable(maic_contact_tests test_spheres.cpp)
target_link_libraries(maic_contact_tests PRIVATE maic::contact GTest::gtest_main)
gtest_discover_tests(maic_contact_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS contact)
