skinview_add_test(anim_tests
  SOURCES transform_test.cpp interval_test.cpp skeleton_test.cpp animation_test.cpp
  LIBS engine_core)
