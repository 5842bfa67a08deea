#pragma once
// SPIR-V back end: compiles GLSL 450 to SPIR-V 1.3 for Vulkan 1.1, in process, with glslang.
// glslang is a PRIVATE dependency of vs11: this header needs only the standard library.
#include <cstdint>
#include <string>
#include <vector>

#include "vs11/glsl_emitter.hpp"
#include "vs11/program.hpp"

namespace vs11 {

enum class ShaderStage { Vertex, Fragment, Compute };

struct SpirvResult {
  std::vector<uint32_t> words;  // the module; words[0] == 0x07230203 (the SPIR-V magic)
  std::string error;            // glslang's info log (or the failing step); empty on success
  bool ok() const { return error.empty() && !words.empty(); }
};

// Compiles GLSL 450 (`#version 450` in the source) for Vulkan 1.1 / SPIR-V 1.3 and validates
// the module with SPIRV-Tools. `name` is the file name glslang puts in its messages
// ("ERROR: name:LINE: ..."). Thread-safe: one mutex serializes every glslang call, since
// glslang keeps global state; glslang::InitializeProcess runs once per process
// (std::call_once) and is never finalized.
SpirvResult compileGlslToSpirv(const std::string& source, ShaderStage stage, const std::string& name = "vs11");

// emitGlsl(program, options), then compileGlslToSpirv(Vertex). On failure `error` starts
// with "GLSL emission failed: " or "SPIR-V compilation failed: ". `program` must have
// passed validation.
SpirvResult emitSpirv(const Program& program, const GlslOptions& options = {});

// What determines the words compileGlslToSpirv produces besides its source and stage: the
// glslang release and SPIR-V generator version this library was built with, and the fixed
// targets and options above. Part of every SPIR-V cache key (engine/vsskin/spirv_cache.hpp),
// so that a rebuild against another glslang misses instead of reusing old modules. Change
// it whenever the compile options change. Example: "glslang 12.0.0, generator 11, GLSL 450
// for Vulkan 1.1, SPIR-V 1.3, validated".
const std::string& spirvBackendVersion();

}  // namespace vs11
