target_sources(core_tests PRIVATE
  inflater_test.cpp
  log_cut_test.cpp
  log_index_test.cpp
  log_mutation_test.cpp
  log_reader_bad_input_test.cpp
  log_reader_test.cpp
  log_segments_test.cpp
  log_summary_test.cpp
  log_writer_test.cpp
  message_decoder_test.cpp)
