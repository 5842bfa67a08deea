# Each target's own include directory (issue 18: libraries that match folders
# and enforce the direction).
#
#   skinview_header_tree(TARGET
#       [DIRECTORIES dir...]         folders whose headers are all public
#       [HEADERS file...]            single public headers
#       [INTERNAL_HEADERS file...]   headers for TARGET's own sources only
#       [INTERNALS name])            an INTERFACE target that opens INTERNAL_HEADERS
#
# The contract:
#  - Paths are relative to the repository root, and a header keeps that
#    spelling wherever it is included: "vs11/program.hpp", "engine/anim/pose.hpp".
#  - ${CMAKE_BINARY_DIR}/include/TARGET/ is a tree of symbolic links to exactly
#    those folders and files, nothing else. It is TARGET's only include
#    directory in the build (PUBLIC, or INTERFACE for an INTERFACE library);
#    installed, it is include/skinview. A target thus sees its own headers and
#    those of the targets it links, and no others: the repository root is no
#    one's include path, so a lower layer including a higher one (or a header
#    of a library it does not link) fails to compile.
#  - INTERNAL_HEADERS get a second tree, include/TARGET_internals/, PRIVATE to
#    TARGET. INTERNALS names an INTERFACE target with that tree that also links
#    TARGET: the module's own tests link it to reach the internals.
#  - The links are made at configure time. A header added to a DIRECTORIES
#    folder is visible at once; a new HEADERS entry needs a configure (the
#    caller's CONFIGURE_DEPENDS glob does that). Links a previous configure made
#    that the lists no longer name are removed.
#  - TARGET's properties SKINVIEW_HEADER_DIRECTORIES and SKINVIEW_PUBLIC_HEADERS
#    hold the two public lists: cmake/install.cmake installs exactly those.
include_guard(GLOBAL)

# Links ROOT/<path> -> <repository>/<path> for each path; removes every other
# symbolic link under ROOT.
function(_skinview_link_tree root)
  set(wanted)
  foreach(rel IN LISTS ARGN)
    set(source ${PROJECT_SOURCE_DIR}/${rel})
    if(NOT EXISTS ${source})
      message(FATAL_ERROR "skinview_header_tree: ${rel} is not in the repository")
    endif()
    set(link ${root}/${rel})
    list(APPEND wanted ${link})
    get_filename_component(parent ${link} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(IS_SYMLINK ${link})
      file(READ_SYMLINK ${link} target)
      if(target STREQUAL source)
        continue()
      endif()
      file(REMOVE ${link})
    endif()
    file(CREATE_LINK ${source} ${link} SYMBOLIC)
  endforeach()
  # CMP0009 (NEW since 3.25's minimum): the glob lists a linked folder without
  # entering it, and file(REMOVE) removes a link, never what it points to.
  file(GLOB_RECURSE entries LIST_DIRECTORIES true ${root}/*)
  foreach(entry IN LISTS entries)
    if(IS_SYMLINK ${entry} AND NOT entry IN_LIST wanted)
      file(REMOVE ${entry})
    endif()
  endforeach()
endfunction()

function(skinview_header_tree target)
  cmake_parse_arguments(PARSE_ARGV 1 H "" "INTERNALS" "DIRECTORIES;HEADERS;INTERNAL_HEADERS")
  if(H_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "skinview_header_tree(${target}): unknown arguments ${H_UNPARSED_ARGUMENTS}")
  endif()
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  set(tree ${CMAKE_BINARY_DIR}/include/${target})
  _skinview_link_tree(${tree} ${H_DIRECTORIES} ${H_HEADERS})
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${tree}> $<INSTALL_INTERFACE:include/skinview>)
  set_property(TARGET ${target} PROPERTY SKINVIEW_HEADER_DIRECTORIES ${H_DIRECTORIES})
  set_property(TARGET ${target} PROPERTY SKINVIEW_PUBLIC_HEADERS ${H_HEADERS})
  if(H_INTERNAL_HEADERS)
    set(internal ${CMAKE_BINARY_DIR}/include/${target}_internals)
    _skinview_link_tree(${internal} ${H_INTERNAL_HEADERS})
    target_include_directories(${target} PRIVATE ${internal})
    if(H_INTERNALS)
      add_library(${H_INTERNALS} INTERFACE)
      target_include_directories(${H_INTERNALS} INTERFACE ${internal})
      target_link_libraries(${H_INTERNALS} INTERFACE ${target})
    endif()
  elseif(H_INTERNALS)
    message(FATAL_ERROR "skinview_header_tree(${target}): INTERNALS without INTERNAL_HEADERS")
  endif()
endfunction()
