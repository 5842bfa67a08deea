# Test-time peer check of vs11's bytecode against MojoShader (Debian 12:
# libmojoshader-dev). MojoShader is linked into peer_tests only, never into
# vs11 or skinview.
if(SKINVIEW_FUZZ)
  # The fuzzing tree builds the CPU tests alone; the peer check is not one.
  return()
endif()

find_path(MOJOSHADER_INCLUDE_DIR mojoshader.h PATH_SUFFIXES mojoshader)
find_library(MOJOSHADER_LIBRARY mojoshader)
if(NOT MOJOSHADER_INCLUDE_DIR OR NOT MOJOSHADER_LIBRARY)
  # Never skipped silently: a tree without the peer would quietly test less.
  message(FATAL_ERROR
    "MojoShader not found (mojoshader.h: ${MOJOSHADER_INCLUDE_DIR}, library: ${MOJOSHADER_LIBRARY}). "
    "tests/peers needs it: install it with `apt-get install libmojoshader-dev` (Debian 12), "
    "or set MOJOSHADER_INCLUDE_DIR and MOJOSHADER_LIBRARY.")
endif()

skinview_add_test(peer_tests SOURCES mojoshader_peer_test.cpp LIBS vs11)
# SYSTEM: the -W flags of skinview_warnings do not apply to MojoShader's header.
target_include_directories(peer_tests SYSTEM PRIVATE "${MOJOSHADER_INCLUDE_DIR}")
target_link_libraries(peer_tests PRIVATE "${MOJOSHADER_LIBRARY}")
