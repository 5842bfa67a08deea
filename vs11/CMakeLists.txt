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
target_include_directories(vs11 PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/skinview>)
target_link_libraries(vs11 PRIVATE $<BUILD_INTERFACE:skinview_warnings>
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# Debian's glslang is built without RTTI: UBSan's vptr check would reference
# typeinfo for glslang's classes that the library does not have.
if(SKINVIEW_SANITIZE OR SKINVIEW_FUZZ)
  set_source_files_properties(spirv_backend.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
