# A program of someone else's that embeds the skinview engine from an
# installed tree: find_package(skinview) and one frame of the built-in arm,
# skinned on the CPU, rendered headlessly to a PNG (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(skinview_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(skinview 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skinview::engine)
