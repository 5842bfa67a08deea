# Shared test support: the validated GPU context and the process runner.
add_library(skinview_test_support STATIC gpu_test_context.cpp run_process.cpp)
target_link_libraries(skinview_test_support PUBLIC engine GTest::gtest PRIVATE skinview_warnings)
target_compile_definitions(skinview_test_support PRIVATE
  SKINVIEW_EXECUTABLE="$<TARGET_FILE:skinview>"
  SKINVIEW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output/shared")
add_dependencies(skinview_test_support skinview)
