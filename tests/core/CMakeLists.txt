# One test executable for skillscope::core; each subfolder adds its sources.
add_executable(core_tests)
target_link_libraries(core_tests PRIVATE skillscope::core skillscope::test_support
                                         GTest::gtest_main ZLIB::ZLIB)
if(TARGET PkgConfig::ISAL)
  target_compile_definitions(core_tests PRIVATE SKILLSCOPE_HAVE_ISAL=1)
endif()
skillscope_warnings(core_tests)
add_subdirectory(log)
add_subdirectory(world)
add_subdirectory(motion)
add_subdirectory(skills)
include(GoogleTest)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
