# Live: the league's network feeds through the same world builder, analyzers and SDA the
# log commands use, recorded as they arrive; and a log played back onto the feeds.
skillscope_library(live live_feed.cpp live_loop.cpp live_session.cpp live_status.cpp log_player.cpp
                   record_writer.cpp streams.cpp PRIVATE_HEADERS record_writer.h)
target_link_libraries(skillscope_live PUBLIC skillscope::replay skillscope::analyzers skillscope::net
                                             skillscope::skills skillscope::world skillscope::log
                                             skillscope::common Threads::Threads)
