# One GoogleTest executable per module, each registered with CTest.
#   skinview_add_test(NAME SOURCES ... LIBS ...)
# A test sees "tests/..." (skinview_test_headers) and the headers of the LIBS it
# links, nothing else: a test of a module's internals links its INTERNALS
# target (vs11_internals), never the repository root.
function(skinview_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} skinview_test_headers GTest::gtest GTest::gtest_main skinview_warnings)
  # In the fuzzing tree the libraries under test stay at -O1 (the fuzzers'
  # speed); the test code itself is built at -O0, which compiles in about 60 %
  # of the time and is still fully instrumented.
  if(SKINVIEW_FUZZ)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  target_compile_definitions(${name} PRIVATE
    SKINVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKINVIEW_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output/${name}")
  # The suite's own cache folder (engine/util/cache_dir.hpp), never the user's
  # ~/.cache; the skinview processes the CLI tests start inherit it.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "SKINVIEW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-output/cache")
endfunction()

# Test support (tests/support): the CPU part (the golden-image harness, the
# test-only meshes and pose jobs) in both trees, the GPU context and the
# process runner in the normal tree only.
add_subdirectory(support)

# The tests that link engine_core (or vs11) alone: the fuzzing tree
# (SKINVIEW_FUZZ, clang with ASan+UBSan) builds and runs exactly these.
add_subdirectory(image)
add_subdirectory(anim)
add_subdirectory(skin)
add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(vs11)
add_subdirectory(vsskin)
add_subdirectory(view)
add_subdirectory(util)
if(SKINVIEW_FUZZ)
  return()
endif()

# The rest need Vulkan (engine) or the skinview executable.
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(viewer)
add_subdirectory(bad-inputs)
add_subdirectory(peers)
add_subdirectory(install)
add_subdirectory(layering)
