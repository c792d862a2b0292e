# The coating engine alone, and its components through maic::invoke and the maic command.
# See cmake/MaicPluginTests.cmake.
maic_plugin_test_suites(coating)
