# The viewer's pure logic: key bindings, drags, time, cameras, --script parsing.
skinview_add_test(viewer_tests
  SOURCES viewer_controls_test.cpp input_script_test.cpp
  LIBS skinview_viewer_logic engine)
