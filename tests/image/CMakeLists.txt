# PNG::PNG is linked directly because png_io_test writes palette, gray and
# 16-bit files with libpng itself to test the reader's conversions; ZLIB::ZLIB
# because png_encode_test inflates the encoder's rows with zlib. The
# contact sheet test checks its sheet with the golden harness (tests/support).
skinview_add_test(image_tests
  SOURCES png_io_test.cpp png_encode_test.cpp yuv420_test.cpp png_write_queue_test.cpp mip_chain_test.cpp image_compare_test.cpp contact_sheet_test.cpp edge_mask_test.cpp
  LIBS engine_core skinview_cpu_test_support PNG::PNG ZLIB::ZLIB)
