# Shared test support.
#
# skinview_cpu_test_support (both trees: no Vulkan, links engine_core): the
# golden-image harness (golden.hpp), the meshes made by code (procedural_mesh.hpp)
# and the animation jobs only tests use (pose_jobs.hpp). Test code, never linked
# into the product; support_tests tests it.
add_library(skinview_cpu_test_support STATIC golden.cpp procedural_mesh.cpp pose_jobs.cpp)
target_link_libraries(skinview_cpu_test_support PUBLIC engine_core skinview_test_headers
  PRIVATE fmt::fmt skinview_warnings)
skinview_add_test(support_tests
  SOURCES golden_test.cpp procedural_mesh_test.cpp
  LIBS skinview_cpu_test_support)

if(SKINVIEW_FUZZ)
  return()
endif()

# skinview_test_support (normal tree): the validated GPU context, the process
# runner and stills of static meshes (static_mesh_still.hpp), with the CPU
# part above.
add_library(skinview_test_support STATIC gpu_test_context.cpp run_process.cpp static_mesh_still.cpp)
target_link_libraries(skinview_test_support PUBLIC engine skinview_cpu_test_support GTest::gtest PRIVATE skinview_warnings)
target_compile_definitions(skinview_test_support PRIVATE
  SKINVIEW_EXECUTABLE="$<TARGET_FILE:skinview>"
  SKINVIEW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output/shared")
add_dependencies(skinview_test_support skinview)
