# libFuzzer targets (docs/fuzzing.md), configured only with SKINVIEW_FUZZ=ON
# (clang; the top-level CMakeLists.txt instruments every object with
# ASan+UBSan and fuzzer-no-link). scripts/fuzz builds and runs them.
#   fuzz_vs11           vs11 front end: source text -> GLSL text (+ interpreter, round trip)
#   fuzz_native_model   engine/model/native_format.hpp parseNativeModel
#   fuzz_gltf_model     engine/model/gltf_loader.hpp parseGltfModel
#   fuzz_x_model        engine/model/x_loader.hpp parseXModel
#   fuzz_bytecode       vs11 bytecode, C DWORD arrays and DX8 declarations (+ the writer's round trip)
# fuzz_seed_models and fuzz_bytecode_seeds write seeds at run time.
add_custom_target(fuzzers)

function(skinview_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} skinview_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

skinview_add_fuzzer(fuzz_vs11 SOURCES vs11_frontend_fuzz.cpp LIBS vs11)
skinview_add_fuzzer(fuzz_native_model SOURCES native_model_fuzz.cpp LIBS engine_core)
skinview_add_fuzzer(fuzz_gltf_model SOURCES gltf_model_fuzz.cpp LIBS engine_core)
skinview_add_fuzzer(fuzz_bytecode SOURCES bytecode_fuzz.cpp LIBS vs11)
skinview_add_fuzzer(fuzz_x_model SOURCES x_model_fuzz.cpp LIBS engine_core)

add_executable(fuzz_bytecode_seeds bytecode_seeds.cpp)
target_link_libraries(fuzz_bytecode_seeds PRIVATE vs11 skinview_warnings)
add_dependencies(fuzzers fuzz_bytecode_seeds)

add_executable(fuzz_seed_models seed_models.cpp)
target_link_libraries(fuzz_seed_models PRIVATE engine_core skinview_test_headers skinview_warnings)  # tests/model/test_models.hpp
add_dependencies(fuzzers fuzz_seed_models)
