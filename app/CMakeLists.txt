# skinview: the executable (CLI, and later the window).
add_executable(skinview
  main.cpp
  gpu_session.cpp
  devices_command.cpp
  render_command.cpp
  render_options.cpp
  info_command.cpp
  pose_command.cpp
  export_command.cpp
  model_source.cpp
  output_path.cpp
  option_parsing.cpp
  shader_command.cpp
  shader_run.cpp
  shader_source.cpp
  compare_command.cpp
  progress_report.cpp
)
target_link_libraries(skinview PRIVATE engine CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json skinview_warnings)
target_compile_definitions(skinview PRIVATE SKINVIEW_VERSION="${PROJECT_VERSION}"
  SKINVIEW_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders/skin")
