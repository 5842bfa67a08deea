# vs11: the vs_1_1 assembly front end, transpiler and CPU interpreter.
# Knows nothing of Vulkan or the engine.
add_library(vs11 STATIC
  version.cpp
)
target_include_directories(vs11 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vs11 PRIVATE skinview_warnings)
