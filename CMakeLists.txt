# Skinview: skinned mesh animation on a software Vulkan stack.
# Targets, one layer each (docs/architecture.md): vs11 (static, no Vulkan) <-
# engine_core (static, no Vulkan) <- engine (static, Vulkan) <- skinview (executable).
cmake_minimum_required(VERSION 3.25)
project(skinview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SKINVIEW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKINVIEW_BUILD_TESTS "Build the GoogleTest executables" ON)
option(SKINVIEW_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
# The fuzzing tree (docs/fuzzing.md, scripts/fuzz): clang only; builds vs11,
# engine_core, the libFuzzer targets in fuzz/ and, with SKINVIEW_BUILD_TESTS,
# the unit tests that need neither Vulkan nor the skinview executable, all
# under AddressSanitizer and UndefinedBehaviorSanitizer.
option(SKINVIEW_FUZZ "Build only vs11, engine_core, the fuzz targets and the CPU tests (clang, ASan+UBSan)" OFF)

# Warning flags for our own code only: link this INTERFACE target privately.
# (-Wnull-dereference is left out: GCC 12 reports false positives from inlined
# standard-library and CLI11 code at -O2.)
add_library(skinview_warnings INTERFACE)
target_compile_options(skinview_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(SKINVIEW_WERROR)
  target_compile_options(skinview_warnings INTERFACE -Werror)
endif()

if(SKINVIEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKINVIEW_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14, "
                        "or run scripts/fuzz --build-only")
  endif()
  if(SKINVIEW_SANITIZE)
    message(FATAL_ERROR "SKINVIEW_FUZZ already builds with ASan+UBSan: leave SKINVIEW_SANITIZE off")
  endif()
  # Every object is instrumented for coverage (fuzzer-no-link); only the fuzz
  # executables link libFuzzer's main (-fsanitize=fuzzer, fuzz/CMakeLists.txt).
  # -O1 and -gline-tables-only come after the build type's flags, so they win
  # over them; line tables are all a symbolized sanitizer report needs, and
  # build in a fraction of the time of full debug information.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SKINVIEW_SANITIZE_BUILD)
  set(SKINVIEW_BUILD_BENCHMARKS OFF)
  # clang's -Wdouble-promotion also fires where a float meets a double in
  # arithmetic and comparisons, which gcc's does not; the gcc build (CI's first
  # step) enforces the project's warning set, this tree looks for memory errors.
  target_compile_options(skinview_warnings INTERFACE -Wno-double-promotion)
elseif(SKINVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SKINVIEW_SANITIZE_BUILD)
endif()

# Every dependency is a Debian 12 package (see scripts/lib/common.sh).
# Vulkan: headers only, the loader is opened at run time. The fuzzing tree
# builds nothing that needs Vulkan, the window or the CLI library.
if(NOT SKINVIEW_FUZZ)
  find_package(Vulkan 1.3 REQUIRED)
  find_package(glfw3 CONFIG REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
endif()
find_package(glslang CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
# libstb-dev: stb_image's declarations (<stb/stb_image.h>) and its compiled
# library, which tinygltf's shared library already decodes images with.
find_library(SKINVIEW_STB_LIBRARY stb REQUIRED)
find_path(SKINVIEW_STB_INCLUDE stb/stb_image.h REQUIRED)
# libdeflate (libdeflate-dev) ships no CMake package in Debian 12: the PNG
# encoder's deflate (engine/image/png_encode.hpp).
find_library(SKINVIEW_DEFLATE_LIBRARY deflate REQUIRED)
find_path(SKINVIEW_DEFLATE_INCLUDE libdeflate.h REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# Compressed glTF geometry: EXT_meshopt_compression and KHR_draco_mesh_compression.
find_package(meshoptimizer CONFIG REQUIRED)
find_package(draco CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Every library exposes its own folders as its include directory, never the
# repository root (cmake/skinview_headers.cmake); tests/layering proves it.
include(cmake/skinview_headers.cmake)
# tests/ as "tests/...": the test code's own headers, for the tests, the
# benchmarks and the fuzz seed writers (which reuse tests/model's models).
add_library(skinview_test_headers INTERFACE)
skinview_header_tree(skinview_test_headers DIRECTORIES tests)

add_subdirectory(vs11)
add_subdirectory(shaders)
if(SKINVIEW_FUZZ)
  # engine/CMakeLists.txt stops after engine_core in this tree.
  add_subdirectory(engine)
  add_subdirectory(fuzz)
else()
  add_subdirectory(engine)
  add_subdirectory(app)
endif()

if(NOT SKINVIEW_FUZZ)
  include(cmake/install.cmake)
endif()

if(SKINVIEW_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The benchmarks link the tests' support library (tests/support), so they
# come with the tests.
if(SKINVIEW_BUILD_BENCHMARKS AND SKINVIEW_BUILD_TESTS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
elseif(SKINVIEW_BUILD_BENCHMARKS)
  message(STATUS "skinview: no benchmarks without SKINVIEW_BUILD_TESTS (they use the tests' support library)")
endif()
