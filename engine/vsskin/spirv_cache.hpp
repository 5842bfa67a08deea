#pragma once
// Compiled SPIR-V kept on disk, so that a second run skips glslang: the same
// calls as vs11's compileGlslToSpirv and emitSpirv, with a cache in front.
//
// Entries are <cache folder>/spirv/<key>.spv (see engine/util/cache_dir.hpp for
// the folder), raw SPIR-V words in host byte order. The key is the SHA-256 of the
// GLSL text, the stage, vs11::spirvBackendVersion() (glslang release and compile
// options) and SKINVIEW_VERSION, so that any change to them misses. A file that
// fails the structural check (magic 0x07230203, whole words, at most
// kMaxSpirvCacheFileBytes, a SPIR-V header, instructions that end exactly at
// the end of the file, the last one OpFunctionEnd) is compiled again and
// rewritten. Failed compiles are not
// cached. No cache folder (--no-cache, SKINVIEW_CACHE_DIR=off): plain compiles.
// A folder that cannot be written: plain compiles too, and one note on stderr
// per process.
//
// For the renderers only; `skinview shader` (the translator's own command line)
// always compiles, so that it shows what glslang does now.
#include <cstdint>
#include <string>

#include "vs11/glsl_emitter.hpp"
#include "vs11/program.hpp"
#include "vs11/spirv_backend.hpp"

namespace skinview::vsskin {

inline constexpr uint64_t kMaxSpirvCacheFileBytes = uint64_t{16} << 20;

// vs11::compileGlslToSpirv(source, stage, name), or the cached words of an
// earlier success. `name` appears in glslang's messages only, so it is not part
// of the key. Thread-safe.
vs11::SpirvResult compileGlslToSpirvCached(const std::string& source, vs11::ShaderStage stage,
                                           const std::string& name = "vs11");

// vs11::emitSpirv(program, options) through compileGlslToSpirvCached: the same
// words and the same error prefixes ("GLSL emission failed: ", "SPIR-V
// compilation failed: ").
vs11::SpirvResult emitSpirvCached(const vs11::Program& program, const vs11::GlslOptions& options = {});

// The entry name's key: 64 lower-case hex digits.
std::string spirvCacheKey(const std::string& source, vs11::ShaderStage stage);

// How many times the functions above have called glslang in this process
// (misses, bad entries, no cache). For tests: a hit leaves it unchanged.
uint64_t spirvCacheCompileCount();

}  // namespace skinview::vsskin
