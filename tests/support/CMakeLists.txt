# Shared builders for the tests: synthetic logs with chosen records, temporary folders.
add_library(skillscope_test_support STATIC log_builder.cpp messages.cpp temp_dir.cpp run_command.cpp synthetic_match.cpp scripted_scene.cpp
            synthetic_vision.cpp world_test_util.cpp)
add_library(skillscope::test_support ALIAS skillscope_test_support)
target_include_directories(skillscope_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope_test_support PUBLIC skillscope::core PRIVATE ZLIB::ZLIB)
skillscope_warnings(skillscope_test_support)
