# Fuzz targets (docs: README "Fuzzing"). Every build replays the committed corpus and
# reproducers through a plain driver (ctest fuzz_replay_*); with clang each target is also
# a libFuzzer binary (fuzz_*), run by scripts/fuzz.sh.
add_library(skillscope_fuzz_support STATIC fuzz_input_file.cpp)
target_include_directories(skillscope_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope_fuzz_support PUBLIC ZLIB::ZLIB)

set(SKILLSCOPE_FUZZ_TARGETS log_reader world_builder config database)
foreach(name IN LISTS SKILLSCOPE_FUZZ_TARGETS)
  add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE skillscope::analyzers skillscope::core skillscope_fuzz_support)
  skillscope_warnings(fuzz_replay_${name})
  add_test(NAME fuzz_replay_${name}
           COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/reproducers/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz_replay)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE skillscope::analyzers skillscope::core skillscope_fuzz_support)
  endif()
endforeach()
