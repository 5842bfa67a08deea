# skinview: the executable (CLI and the viewer window).
add_subdirectory(viewer)

# Dear ImGui (libimgui-dev): the library with its GLFW back end, and its
# Vulkan back end compiled here from the sources Debian ships, with
# IMGUI_IMPL_VULKAN_NO_PROTOTYPES so that it calls Vulkan through our loader
# (libimgui.a's own copy links vkXxx symbols directly, which we do not).
find_library(SKINVIEW_IMGUI_LIBRARY imgui REQUIRED)
find_path(SKINVIEW_IMGUI_INCLUDE imgui.h PATH_SUFFIXES imgui REQUIRED)
find_file(SKINVIEW_IMGUI_VULKAN_BACKEND imgui_impl_vulkan.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
add_library(skinview_imgui_vulkan STATIC ${SKINVIEW_IMGUI_VULKAN_BACKEND})
target_include_directories(skinview_imgui_vulkan SYSTEM PUBLIC ${SKINVIEW_IMGUI_INCLUDE} ${SKINVIEW_IMGUI_INCLUDE}/backends)
target_compile_definitions(skinview_imgui_vulkan PUBLIC IMGUI_IMPL_VULKAN_NO_PROTOTYPES VK_NO_PROTOTYPES)
target_link_libraries(skinview_imgui_vulkan PUBLIC Vulkan::Headers ${SKINVIEW_IMGUI_LIBRARY})

# The command line's own logic that needs no Vulkan and no window (frame
# planning, option values, the video encoder on its pipe), unit tested by
# tests/app. Its header tree is the app/ folder ("app/..."), seen by the app
# and its tests only.
add_library(skinview_app_logic STATIC
  frame_plan.cpp
  option_parsing.cpp
  video_output.cpp
  pipe_feed.cpp
)
skinview_header_tree(skinview_app_logic DIRECTORIES app)
target_link_libraries(skinview_app_logic PUBLIC engine_core PRIVATE fmt::fmt skinview_warnings)

add_executable(skinview
  main.cpp
  messages.cpp
  gpu_session.cpp
  devices_command.cpp
  render_command.cpp
  render_options.cpp
  info_command.cpp
  pose_command.cpp
  export_command.cpp
  model_source.cpp
  output_path.cpp
  shader_command.cpp
  shader_bytecode_command.cpp
  shader_run.cpp
  shader_source.cpp
  compare_command.cpp
  compare_report.cpp
  progress_report.cpp
  view_command.cpp
  diff_command.cpp
  image_check.cpp
  json_report.cpp
  startup_timings.cpp
  viewer/glfw_window.cpp
  viewer/imgui_layer.cpp
  viewer/viewer_input.cpp
  viewer/viewer_model.cpp
  viewer/viewer_panel.cpp
  viewer/viewer_window.cpp
  viewer/window_recording.cpp
)
target_link_libraries(skinview PRIVATE skinview_app_logic skinview_viewer_logic engine skinview_imgui_vulkan glfw CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json skinview_warnings)
target_compile_definitions(skinview PRIVATE SKINVIEW_VERSION="${PROJECT_VERSION}")
