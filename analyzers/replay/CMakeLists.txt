# The replay engine behind the GUI (frame cache, workers, lanes): Qt-free, tested without Qt.
add_library(skillscope_replay STATIC frame_cache.cpp frame_view.cpp lanes.cpp replay_config.cpp replay_session.cpp)
add_library(skillscope::replay ALIAS skillscope_replay)
target_include_directories(skillscope_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope_replay PUBLIC skillscope::analyzers skillscope::core Threads::Threads)
skillscope_warnings(skillscope_replay)
