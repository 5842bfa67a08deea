skinview_add_test(vs11_tests
  SOURCES
    bytecode_test.cpp
    diagnostics_test.cpp
    disassembler_test.cpp
    glsl_emitter_test.cpp
    golden_glsl_test.cpp
    input_mapping_test.cpp
    interpreter_test.cpp
    lexer_test.cpp
    limits_test.cpp
    lighting_test.cpp
    parser_test.cpp
    preprocessor_test.cpp
    robustness_test.cpp
    skinning_test.cpp
    spirv_backend_test.cpp
    validator_test.cpp
    version_test.cpp
  LIBS vs11_internals)  # vs11 and its internal headers (lexer, parser, preprocessor, ...)
# The GLSL back-end tests compile the emitted text with the glslangValidator the build uses
# for its own shaders (a test-time tool only; vs11 itself does not link glslang).
if(GLSLANG_VALIDATOR)
  target_compile_definitions(vs11_tests PRIVATE VS11_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
endif()
# spirv-val (Debian spirv-tools) validates the emitted SPIR-V in golden_glsl_test.
find_program(SPIRV_VAL spirv-val REQUIRED)
target_compile_definitions(vs11_tests PRIVATE SKINVIEW_SPIRV_VAL="${SPIRV_VAL}")
