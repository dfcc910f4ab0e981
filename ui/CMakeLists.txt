# The Qt 6 Widgets front end: it only draws and handles input, over the replay engine's
# value types (analyzers/replay). Nothing below core/ or analyzers/ sees Qt.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg Charts Test)
skillscope_library(ui
  analysis_panels.cpp
  bookmarks_panel.cpp
  clip_frames.cpp
  clip_video.cpp
  event_table_model.cpp
  events_panel.cpp
  field_painter.cpp
  field_transform.cpp
  field_view.cpp
  live_control.cpp
  main_window.cpp
  main_window_actions.cpp
  overlay_painter.cpp
  overlays.cpp
  palette.cpp
  plots_panel.cpp
  playback.cpp
  referee_bar.cpp
  screenshot.cpp
  session_host.cpp
  table1_panel.cpp
  timeline_view.cpp
  variant_panel.cpp
  window_layout.cpp
  window_shot.cpp)
set_target_properties(skillscope_ui PROPERTIES AUTOMOC ON)
# Q_EMIT, Q_SIGNALS, Q_SLOTS: the engine has members named emit.
target_compile_definitions(skillscope_ui PUBLIC QT_NO_KEYWORDS)
target_link_libraries(skillscope_ui PUBLIC skillscope::replay skillscope::live Qt6::Widgets Qt6::Svg Qt6::Charts PRIVATE Qt6::Test)
