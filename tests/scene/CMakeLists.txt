skinview_add_test(scene_tests
  SOURCES arm_test.cpp
  LIBS engine)
