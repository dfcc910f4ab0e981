skillscope_test_executable(log_tests skillscope::log
  inflater_test.cpp
  log_cut_test.cpp
  log_index_test.cpp
  log_mutation_test.cpp
  log_reader_bad_input_test.cpp
  log_reader_test.cpp
  log_segments_test.cpp
  log_summary_test.cpp
  log_writer_test.cpp
  message_decoder_test.cpp
  segment_detector_test.cpp)
target_link_libraries(log_tests PRIVATE ZLIB::ZLIB)
if(TARGET PkgConfig::ISAL)
  target_compile_definitions(log_tests PRIVATE SKILLSCOPE_HAVE_ISAL=1)
endif()
