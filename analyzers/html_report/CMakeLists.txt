# The match report of `skillscope report` (docs/report.md): the report's model over one
# analysed log, its SVG pictures and the self-contained HTML pages. Qt-free.
skillscope_library(html_report html_page.cpp match_report.cpp page_style.cpp svg_plots.cpp
  PRIVATE_HEADERS page_style.h)
target_link_libraries(skillscope_html_report PUBLIC skillscope::analyzers skillscope::log
                                             skillscope::world skillscope::common)
