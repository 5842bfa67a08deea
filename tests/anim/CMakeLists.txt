# pose_jobs (tests/support): the palette, blending and playback jobs only the
# tests use.
skinview_add_test(anim_tests
  SOURCES transform_test.cpp interval_test.cpp skeleton_test.cpp animation_test.cpp
  LIBS engine_core skinview_cpu_test_support)
