# The engine: no Qt below this folder. Each subfolder adds its sources to skillscope_core.
add_library(skillscope_core STATIC)
add_library(skillscope::core ALIAS skillscope_core)
target_include_directories(skillscope_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope_core PUBLIC skillscope::proto Eigen3::Eigen Threads::Threads
                                      PRIVATE ZLIB::ZLIB)
if(TARGET PkgConfig::ISAL)
  target_link_libraries(skillscope_core PRIVATE PkgConfig::ISAL)
  target_compile_definitions(skillscope_core PRIVATE SKILLSCOPE_HAVE_ISAL=1)
endif()
skillscope_warnings(skillscope_core)

add_subdirectory(common)
add_subdirectory(log)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(skills)
add_subdirectory(sim)
