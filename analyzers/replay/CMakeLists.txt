# The replay engine behind the GUI (frame cache, workers, lanes): Qt-free, tested without Qt.
skillscope_library(replay frame_cache.cpp frame_view.cpp lanes.cpp replay_session.cpp)
target_link_libraries(skillscope_replay PUBLIC skillscope::analyzers skillscope::skills skillscope::world
                                        skillscope::log Threads::Threads)
