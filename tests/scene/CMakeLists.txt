skinview_add_test(scene_tests
  SOURCES arm_test.cpp skinned_runtime_test.cpp weight_heat_map_test.cpp morph_test.cpp
  LIBS engine_core skinview_cpu_test_support)
