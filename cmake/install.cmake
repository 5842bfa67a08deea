# `cmake --install BUILD --prefix PREFIX`: the skinview executable (our vs_1_1
# shaders and GLSL are compiled into it: it reads nothing from the source tree),
# its man page (help2man from --help), the docs, the libraries vs11, engine_core
# and engine with their public headers, and a CMake package:
#   find_package(skinview REQUIRED)   ->   skinview::vs11, skinview::engine_core, skinview::engine
# `cpack -G DEB` (in the build folder) makes a .deb whose dependencies
# dpkg-shlibdeps computes from the binary (Debian 12 package names).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS skinview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

find_program(SKINVIEW_HELP2MAN help2man)
if(SKINVIEW_HELP2MAN)
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/skinview.1
    COMMAND ${SKINVIEW_HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
            --name "skinned mesh animation on a software Vulkan stack" --output ${CMAKE_BINARY_DIR}/skinview.1
            $<TARGET_FILE:skinview>
    DEPENDS skinview
    COMMENT "help2man: skinview.1"
    VERBATIM)
  add_custom_target(skinview_man ALL DEPENDS ${CMAKE_BINARY_DIR}/skinview.1)
  install(FILES ${CMAKE_BINARY_DIR}/skinview.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: the man page is not built (apt-get install help2man)")
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Libraries and headers, spelled from the include root as inside the tree
# ("engine/gpu/device.hpp", "vs11/program.hpp", "shaders/shared/frame_uniforms.h").
# The headers are each library's public ones, as skinview_header_tree listed
# them (cmake/skinview_headers.cmake): vs11's internals are not installed. The
# targets' include directory is include/skinview (their INSTALL_INTERFACE).
install(TARGETS vs11 engine_core engine EXPORT skinviewTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(library IN ITEMS vs11 engine_core engine skinview_shaders)
  get_property(folders TARGET ${library} PROPERTY SKINVIEW_HEADER_DIRECTORIES)
  foreach(folder IN LISTS folders)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinview/${folder}
      FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
  endforeach()
  get_property(headers TARGET ${library} PROPERTY SKINVIEW_PUBLIC_HEADERS)
  foreach(header IN LISTS headers)
    get_filename_component(folder ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinview/${folder})
  endforeach()
endforeach()
install(EXPORT skinviewTargets NAMESPACE skinview:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinview)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/skinviewConfig.cmake.in
  ${CMAKE_BINARY_DIR}/skinviewConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinview)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/skinviewConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/skinviewConfig.cmake ${CMAKE_BINARY_DIR}/skinviewConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skinview)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME skinview)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Skinview developers <skinview@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Skinned mesh animation on a software Vulkan stack: vs_1_1 shaders, glTF and .x models")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The shared libraries the binary links (dpkg-shlibdeps), and what it opens at run time.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libvulkan1, mesa-vulkan-drivers")
# --validation needs the layers; render --out NAME.mp4 (and the other videos)
# runs the ffmpeg program.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "vulkan-validationlayers, ffmpeg")
include(CPack)
