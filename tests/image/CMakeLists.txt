skinview_add_test(image_tests
  SOURCES png_io_test.cpp image_compare_test.cpp golden_test.cpp
  LIBS engine)
