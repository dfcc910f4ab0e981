cmake_minimum_required(VERSION 3.22)
project(skillscope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SKILLSCOPE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SKILLSCOPE_BUILD_BENCH "Build the benchmarks under tests/bench" ON)
set(SKILLSCOPE_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Third-party recordings with ground truth used by some tests (skipped when absent)")
option(SKILLSCOPE_BUILD_GUI "Build the Qt 6 GUI (ui/, skillscope-gui)" ON)
option(SKILLSCOPE_USE_ISAL "Inflate gzip logs with ISA-L when it is found" ON)
# scripts/fuzz.sh: coverage instrumentation (and ASan + UBSan) over the whole tree, so
# that the libFuzzer targets in tests/fuzz see the engine's branches. Clang only.
option(SKILLSCOPE_FUZZ_INSTRUMENT "Instrument every target for libFuzzer (clang)" OFF)
if(SKILLSCOPE_FUZZ_INSTRUMENT AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
if(SKILLSCOPE_USE_ISAL)
  pkg_check_modules(ISAL IMPORTED_TARGET libisal)
endif()

# Warnings for the project's own targets only; generated protobuf code keeps its own.
function(skillscope_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# One folder = one library: skillscope_library(NAME SOURCES...) adds the static library
# skillscope_NAME with the alias skillscope::NAME. Headers are included by their path from
# the source root ("core/world/world_frame.h"); tests/core/include_boundaries_test.cpp
# checks that a library includes only the libraries it links.
function(skillscope_library name)
  add_library(skillscope_${name} STATIC ${ARGN})
  add_library(skillscope::${name} ALIAS skillscope_${name})
  target_include_directories(skillscope_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  skillscope_warnings(skillscope_${name})
endfunction()

add_subdirectory(proto)
add_subdirectory(core)
add_subdirectory(analyzers)
if(SKILLSCOPE_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(SKILLSCOPE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
