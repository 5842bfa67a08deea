# One GoogleTest executable per module, each registered with CTest.
#   skinview_add_test(NAME SOURCES ... LIBS ...)
function(skinview_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main skinview_warnings)
  target_compile_definitions(${name} PRIVATE
    SKINVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKINVIEW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output/${name}")
  # The suite's own cache folder (engine/util/cache_dir.hpp), never the user's
  # ~/.cache; the skinview processes the CLI tests start inherit it.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "SKINVIEW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-output/cache")
endfunction()

add_subdirectory(support)
add_subdirectory(image)
add_subdirectory(anim)
add_subdirectory(skin)
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(viewer)
add_subdirectory(vs11)
add_subdirectory(vsskin)
