# The log container: read (plain, gzip), write, index, cut, summary.
skillscope_library(log
  byte_source.cpp
  log_cut.cpp
  inflater.cpp
  log_format.cpp
  log_index.cpp
  log_reader.cpp
  log_summary.cpp
  log_writer.cpp
  message_decoder.cpp
  segment_detector.cpp
  PRIVATE_HEADERS inflater.h posix_file.h)
target_link_libraries(skillscope_log PUBLIC skillscope::common skillscope::proto PRIVATE ZLIB::ZLIB)
if(TARGET PkgConfig::ISAL)
  target_link_libraries(skillscope_log PRIVATE PkgConfig::ISAL)
  target_compile_definitions(skillscope_log PRIVATE SKILLSCOPE_HAVE_ISAL=1)
endif()
