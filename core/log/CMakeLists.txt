target_sources(skillscope_core PRIVATE
  byte_source.cpp
  log_cut.cpp
  inflater.cpp
  log_format.cpp
  log_index.cpp
  log_reader.cpp
  log_summary.cpp
  log_writer.cpp
  message_decoder.cpp)
