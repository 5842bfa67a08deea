skinview_add_test(scene_tests
  SOURCES arm_test.cpp skinned_runtime_test.cpp
  LIBS engine)
