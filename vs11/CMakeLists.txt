# vs11: the vs_1_1 assembly front end, transpiler and CPU interpreter.
# Knows nothing of Vulkan or the engine; C++20 standard library, plus glslang (PRIVATE,
# spirv_backend.cpp only) for the in-process GLSL -> SPIR-V back end.
add_library(vs11 STATIC
  assemble.cpp
  bytecode.cpp
  diagnostics.cpp
  disassembler.cpp
  glsl_emitter.cpp
  include_resolver.cpp
  input_mapping.cpp
  interpreter.cpp
  lexer.cpp
  opcodes.cpp
  parser.cpp
  pp_expression.cpp
  preprocessor.cpp
  program.cpp
  shader_input.cpp
  source.cpp
  spirv_backend.cpp
  validator.cpp
  version.cpp
  vs_declaration.cpp
)
# The public headers: what the engine, the app, the fuzz targets and an
# installed consumer include, with every vs11 header those include. Any other
# header is an internal one, seen by vs11's sources and, through vs11_internals,
# by tests only (tests/vs11, and tests/vsskin's check that its file cap is the
# preprocessor's); a new header is internal until listed here
# (cmake/skinview_headers.cmake). Internal headers are not installed.
set(vs11_public_headers
  assemble.hpp
  bytecode.hpp
  diagnostics.hpp
  disassembler.hpp
  glsl_emitter.hpp
  include_resolver.hpp
  input_mapping.hpp
  input_usage.hpp
  interpreter.hpp
  opcodes.hpp
  program.hpp
  shader_input.hpp
  source.hpp
  spirv_backend.hpp
  vec4.hpp
  vs_declaration.hpp
)
file(GLOB vs11_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(vs11_internal_headers ${vs11_headers})
list(REMOVE_ITEM vs11_internal_headers ${vs11_public_headers})
list(TRANSFORM vs11_public_headers PREPEND vs11/)
list(TRANSFORM vs11_internal_headers PREPEND vs11/)
skinview_header_tree(vs11 HEADERS ${vs11_public_headers}
  INTERNAL_HEADERS ${vs11_internal_headers} INTERNALS vs11_internals)
target_link_libraries(vs11 PRIVATE $<BUILD_INTERFACE:skinview_warnings>
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# Debian's glslang is built without RTTI: UBSan's vptr check would reference
# typeinfo for glslang's classes that the library does not have.
if(SKINVIEW_SANITIZE OR SKINVIEW_FUZZ)
  set_source_files_properties(spirv_backend.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
