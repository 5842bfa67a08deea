# The camera and the overlays' geometry (engine/view, in engine_core): framing,
# presets, the ground grid and the skeleton's lines. No Vulkan here, so the
# fuzzing tree runs it too.
skinview_add_test(view_tests
  SOURCES camera_test.cpp overlay_geometry_test.cpp
  LIBS engine_core skinview_test_headers)
