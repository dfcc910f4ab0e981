# Benchmarks: built with the project, run by hand (not by ctest). Each prints its figures.
# The logs they read (bench_logs.h), generated once and kept between runs.
add_library(skillscope_bench_logs STATIC bench_logs.cpp)
target_link_libraries(skillscope_bench_logs PUBLIC skillscope::config skillscope::sim
                      skillscope::test_support CLI11::CLI11)
skillscope_warnings(skillscope_bench_logs)

add_executable(make_synthetic_log make_synthetic_log.cpp)
target_link_libraries(make_synthetic_log PRIVATE skillscope::test_support CLI11::CLI11)

add_executable(log_read_bench log_read_bench.cpp)
target_link_libraries(log_read_bench PRIVATE skillscope::test_support CLI11::CLI11)
foreach(t make_synthetic_log log_read_bench)
  skillscope_warnings(${t})
endforeach()

add_executable(analyze_bench analyze_bench.cpp)
target_link_libraries(analyze_bench PRIVATE skillscope::analyzers skillscope_bench_logs)
skillscope_warnings(analyze_bench)

add_executable(info_bench info_bench.cpp)
target_link_libraries(info_bench PRIVATE skillscope_bench_logs)
skillscope_warnings(info_bench)

# Runs the skillscope command itself (analyze DIR --jobs N), as a user does.
add_executable(analyze_jobs_bench analyze_jobs_bench.cpp)
target_link_libraries(analyze_jobs_bench PRIVATE skillscope_bench_logs)
target_compile_definitions(analyze_jobs_bench PRIVATE SKILLSCOPE_BIN="$<TARGET_FILE:skillscope>")
add_dependencies(analyze_jobs_bench skillscope)
skillscope_warnings(analyze_jobs_bench)

add_executable(skills_bench skills_bench.cpp)
target_link_libraries(skills_bench PRIVATE skillscope::core CLI11::CLI11)
target_include_directories(skills_bench PRIVATE ${PROJECT_SOURCE_DIR})
skillscope_warnings(skills_bench)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE skillscope::core)
skillscope_warnings(sim_bench)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE skillscope::core skillscope::test_support)
skillscope_warnings(world_bench)

add_executable(replay_bench replay_bench.cpp)
target_link_libraries(replay_bench PRIVATE skillscope::replay skillscope_bench_logs)
skillscope_warnings(replay_bench)
if(SKILLSCOPE_BUILD_GUI)
  add_executable(gui_bench gui_bench.cpp)
  target_link_libraries(gui_bench PRIVATE skillscope::ui skillscope_bench_logs)
  skillscope_warnings(gui_bench)
  add_executable(panels_bench panels_bench.cpp)
  target_link_libraries(panels_bench PRIVATE skillscope::ui skillscope_bench_logs)
  skillscope_warnings(panels_bench)
endif()

add_executable(compare_bench compare_bench.cpp)
target_link_libraries(compare_bench PRIVATE skillscope::compare skillscope_bench_logs)
skillscope_warnings(compare_bench)

add_executable(rollout_bench rollout_bench.cpp)
target_link_libraries(rollout_bench PRIVATE skillscope::sim)
skillscope_warnings(rollout_bench)

add_executable(live_bench live_bench.cpp)
target_link_libraries(live_bench PRIVATE skillscope::live skillscope::config skillscope::test_support
                      CLI11::CLI11)
skillscope_warnings(live_bench)

add_executable(ball_bench ball_bench.cpp)
target_link_libraries(ball_bench PRIVATE skillscope::sim CLI11::CLI11)
skillscope_warnings(ball_bench)

add_executable(fit_play_bench fit_play_bench.cpp)
target_link_libraries(fit_play_bench PRIVATE skillscope::fit_play skillscope_bench_logs skillscope::test_support
                      CLI11::CLI11)
skillscope_warnings(fit_play_bench)

add_executable(division_bench division_bench.cpp)
target_link_libraries(division_bench PRIVATE skillscope::analyzers CLI11::CLI11)
target_compile_definitions(division_bench PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(division_bench)
