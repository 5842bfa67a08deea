skinview_add_test(vs11_tests
  SOURCES version_test.cpp
  LIBS vs11)
