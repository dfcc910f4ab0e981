# The replay engine behind the GUI (frame cache, workers, lanes, the analysis panels'
# rows, queries, playlists, range statistics and bookmarks): Qt-free, tested without Qt.
skillscope_library(replay bookmarks.cpp clip_export.cpp event_query.cpp event_rows.cpp frame_cache.cpp frame_view.cpp lanes.cpp
                   playlist.cpp plot_series.cpp range_stats.cpp replay_session.cpp variant_lanes.cpp
                   variant_run.cpp thread_priority.cpp replay_options.cpp)
target_link_libraries(skillscope_replay PUBLIC skillscope::config skillscope::compare skillscope::analyzers skillscope::skills skillscope::world
                                        skillscope::log Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
