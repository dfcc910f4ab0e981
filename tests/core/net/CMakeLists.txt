skillscope_test_executable(net_tests skillscope::net udp_test.cpp)
