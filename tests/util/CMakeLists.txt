skinview_add_test(util_tests
  SOURCES worker_pool_test.cpp freed_memory_test.cpp
  LIBS engine_core)
