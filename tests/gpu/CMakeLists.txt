skinview_add_test(gpu_tests
  SOURCES check_test.cpp device_select_test.cpp memory_test.cpp offscreen_target_test.cpp translation_test.cpp
    differential_test.cpp ../vs11/random_program.cpp vs_skin_gpu_test.cpp
    sync_validation_test.cpp pipeline_cache_test.cpp
  LIBS engine skinview_test_support)
