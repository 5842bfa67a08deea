# The viewer's pure logic (no GLFW, no Vulkan): controls, state and --script
# replays, unit tested by tests/viewer and linked into the skinview executable.
add_library(skinview_viewer_logic STATIC
  viewer_controls.cpp
  input_script.cpp
)
skinview_header_tree(skinview_viewer_logic DIRECTORIES app/viewer)
target_link_libraries(skinview_viewer_logic PUBLIC engine PRIVATE skinview_warnings)
