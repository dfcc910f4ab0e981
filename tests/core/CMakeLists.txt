# One test executable per engine library (log_tests, world_tests, ...), each linking its
# library and the shared builders; core_tests checks the house rules over the sources.
include(GoogleTest)
function(skillscope_test_executable name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} skillscope::test_support GTest::gtest_main)
  skillscope_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

skillscope_test_executable(core_tests skillscope::core engine_has_no_qt_test.cpp
                           include_boundaries_test.cpp)
if(SKILLSCOPE_BUILD_GUI)
  set(skillscope_with_gui 1)
else()
  set(skillscope_with_gui 0)
endif()
target_compile_definitions(core_tests PRIVATE SKILLSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SKILLSCOPE_LIBRARY_MANIFEST="${SKILLSCOPE_LIBRARY_MANIFEST}"
                           SKILLSCOPE_WITH_GUI=${skillscope_with_gui})
add_subdirectory(common)
add_subdirectory(log)
add_subdirectory(world)
add_subdirectory(motion)
add_subdirectory(skills)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(net)
