add_executable(skinview main.cpp)
target_link_libraries(skinview PRIVATE engine CLI11::CLI11 fmt::fmt skinview_warnings)
