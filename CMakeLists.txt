# Skinview: skinned mesh animation on a software Vulkan stack.
# Targets: vs11 (static, no Vulkan) <- engine (static) <- skinview (executable).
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

if(SKINVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SKINVIEW_SANITIZE_BUILD)
endif()

# Every dependency is a Debian 12 package (see scripts/lib/packages.sh).
find_package(Vulkan 1.3 REQUIRED)          # headers only: the loader is opened at run time
find_package(glslang CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PNG REQUIRED)
# libstb-dev: stb_image's declarations (<stb/stb_image.h>) and its compiled
# library, which tinygltf's shared library already decodes images with.
find_library(SKINVIEW_STB_LIBRARY stb REQUIRED)
find_path(SKINVIEW_STB_INCLUDE stb/stb_image.h REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_subdirectory(vs11)
add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(app)

if(SKINVIEW_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SKINVIEW_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
endif()
