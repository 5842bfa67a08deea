# The viewer's pure logic (no GLFW, no Vulkan): controls, state and --script
# replays, unit tested by tests/viewer and linked into the skinview executable.
add_library(skinview_viewer_logic STATIC
  viewer_controls.cpp
  input_script.cpp
)
target_include_directories(skinview_viewer_logic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinview_viewer_logic PRIVATE engine skinview_warnings)
