# UDP over Asio (Debian's standalone, header-only libasio-dev): the one receiver and sender
# of the league's multicast groups (or unicast addresses) that `live` and `send` use.
skillscope_library(net endpoint.cpp udp_receiver.cpp udp_sender.cpp)
target_link_libraries(skillscope_net PUBLIC skillscope::common PRIVATE Threads::Threads)
target_compile_definitions(skillscope_net PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
