# GLSL shaders of our own, compiled to SPIR-V at build time with glslangValidator
# and embedded as uint32_t arrays in generated headers ("shaders/mesh.vert.spv.h").
# glslangValidator writes a depfile, so editing an #included header recompiles.
# The fuzzing tree adds this folder too, for the embedded skinning shaders at
# the end: nothing there links skinview_shaders, so no GLSL is compiled.
set(SKINVIEW_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${SKINVIEW_SHADER_OUT}/shaders)
file(MAKE_DIRECTORY ${SKINVIEW_SHADER_OUT}/shaders/bench)

set(glsl_sources
  mesh.vert
  mesh.frag
  fixed_function.frag
  overlay.vert
  overlay.frag
  bench/skin4_hand.vert       # tests/bench/gpu_skinning_bench.cpp only
  bench/passthrough_lit.vert  # tests/bench/gpu_skinning_bench.cpp only
)

set(generated_headers)
foreach(src IN LISTS glsl_sources)
  string(MAKE_C_IDENTIFIER "${src}_spv" array_name)
  set(out ${SKINVIEW_SHADER_OUT}/shaders/${src}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.1
            -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${array_name}
            --depfile ${out}.d
            -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
    MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/${src}
    DEPFILE ${out}.d
    COMMENT "glslang: ${src}"
    VERBATIM)
  list(APPEND generated_headers ${out})
endforeach()

add_custom_target(skinview_shaders_spirv DEPENDS ${generated_headers})

# Consumers include "shaders/<name>.spv.h" (generated) and the shared C++/GLSL
# structs ("shaders/shared/*.h", this target's header tree).
add_library(skinview_shaders INTERFACE)
target_include_directories(skinview_shaders INTERFACE ${SKINVIEW_SHADER_OUT})
skinview_header_tree(skinview_shaders DIRECTORIES shaders/shared)
add_dependencies(skinview_shaders skinview_shaders_spirv)

# Our vs_1_1 skinning shaders (shaders/skin/*.vsh), embedded in engine_core as
# text (engine/vsskin/builtin_shaders.hpp): `builtin:skin4_dx9.vsh` names one,
# and skinview picks one by a model's influences without a file on disk.
file(GLOB skin_shaders CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skin/*.vsh)
list(SORT skin_shaders)
set(SKINVIEW_BUILTIN_SHADERS_CPP ${SKINVIEW_SHADER_OUT}/builtin_shaders.cpp PARENT_SCOPE)
add_custom_command(
  OUTPUT ${SKINVIEW_SHADER_OUT}/builtin_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SKINVIEW_SHADER_OUT}/builtin_shaders.cpp "-DINPUTS=${skin_shaders}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${skin_shaders} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "embedding shaders/skin/*.vsh"
  VERBATIM)
# engine_core compiles the file (in the fuzzing tree too); this target makes it
# (engine/CMakeLists.txt depends on it).
add_custom_target(skinview_builtin_shaders DEPENDS ${SKINVIEW_SHADER_OUT}/builtin_shaders.cpp)
