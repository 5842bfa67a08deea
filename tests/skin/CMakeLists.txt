skinview_add_test(skin_tests
  SOURCES skinning_test.cpp parallel_skinning_test.cpp
  LIBS engine_core)
