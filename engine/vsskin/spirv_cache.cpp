#include "engine/vsskin/spirv_cache.hpp"

#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "engine/util/cache_dir.hpp"
#include "engine/util/cache_file.hpp"
#include "engine/util/sha256.hpp"

namespace skinview::vsskin {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203;
constexpr size_t kSpirvHeaderWords = 5;  // magic, version, generator, bound, schema
constexpr uint32_t kOpFunctionEnd = 56;

std::atomic<uint64_t> gCompileCount{0};

const char* stageName(vs11::ShaderStage stage) {
  switch (stage) {
    case vs11::ShaderStage::Vertex: return "vertex";
    case vs11::ShaderStage::Fragment: return "fragment";
    case vs11::ShaderStage::Compute: return "compute";
  }
  return "unknown";
}

// Each field with its length first, so that no two different field lists hash
// the same text.
void hashField(Sha256& hash, std::string_view field) {
  hash.update(std::to_string(field.size()));
  hash.update(":");
  hash.update(field);
  hash.update("\n");
}

// An entry is the module's words followed by the SHA-256 of their bytes. The
// digest catches what a structural check cannot (a flipped bit inside an
// operand, a module cut at a function boundary): a cache hit skips SPIRV-Tools
// validation, and an invalid module can crash a driver.
constexpr size_t kDigestBytes = 32;

Sha256Digest digestOf(std::span<const std::byte> bytes) {
  Sha256 hash;
  hash.update(bytes);
  return hash.digest();
}

std::vector<std::byte> entryOf(std::span<const uint32_t> words) {
  const std::span<const std::byte> bytes = std::as_bytes(words);
  const Sha256Digest digest = digestOf(bytes);
  std::vector<std::byte> entry(bytes.begin(), bytes.end());
  for (uint8_t b : digest) entry.push_back(static_cast<std::byte>(b));
  return entry;
}

// The words of a cache entry, or std::nullopt when it fails a check: the
// digest, whole words, the SPIR-V header, instruction lengths that end exactly
// at the end, and OpFunctionEnd last (a torn, truncated or foreign file).
std::optional<std::vector<uint32_t>> wordsOfEntry(std::span<const std::byte> entry) {
  if (entry.size() < kDigestBytes) return std::nullopt;
  const std::span<const std::byte> bytes = entry.first(entry.size() - kDigestBytes);
  const Sha256Digest digest = digestOf(bytes);
  if (std::memcmp(digest.data(), entry.data() + bytes.size(), kDigestBytes) != 0) return std::nullopt;
  if (bytes.size() % 4 != 0 || bytes.size() < kSpirvHeaderWords * 4) return std::nullopt;
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != kSpirvMagic || words[3] == 0 || words[4] != 0) return std::nullopt;
  size_t at = kSpirvHeaderWords;
  uint32_t lastOpcode = 0;
  while (at < words.size()) {
    const uint32_t wordCount = words[at] >> 16;  // instruction length, opcode included
    if (wordCount == 0 || wordCount > words.size() - at) return std::nullopt;
    lastOpcode = words[at] & 0xffff;
    at += wordCount;
  }
  // Functions come last in a module: its last instruction is an OpFunctionEnd.
  if (lastOpcode != kOpFunctionEnd) return std::nullopt;
  return words;
}

void noteUnwritableOnce(const std::string& reason) {
  static std::once_flag once;
  std::call_once(once, [&] { std::fprintf(stderr, "skinview: note: compiled SPIR-V is not cached: %s\n", reason.c_str()); });
}

vs11::SpirvResult compileCounted(const std::string& source, vs11::ShaderStage stage, const std::string& name) {
  gCompileCount.fetch_add(1);
  return vs11::compileGlslToSpirv(source, stage, name);
}

}  // namespace

std::string spirvCacheKey(const std::string& source, vs11::ShaderStage stage) {
  Sha256 hash;
  hashField(hash, "skinview SPIR-V cache entry 2");  // 2: words + SHA-256
  hashField(hash, SKINVIEW_VERSION);
  hashField(hash, vs11::spirvBackendVersion());
  hashField(hash, stageName(stage));
  hashField(hash, source);
  return toHex(hash.digest());
}

vs11::SpirvResult compileGlslToSpirvCached(const std::string& source, vs11::ShaderStage stage,
                                           const std::string& name) {
  const CacheDir cache = resolveCacheDir();
  if (!cache) return compileCounted(source, stage, name);
  const std::filesystem::path folder = *cache.path / "spirv";
  const std::filesystem::path entry = folder / (spirvCacheKey(source, stage) + ".spv");

  // Unreadable or bad entries are rebuilt below; only a good one is a hit.
  Result<std::optional<std::vector<std::byte>>> stored = readCacheFile(entry, kMaxSpirvCacheFileBytes);
  if (stored && stored->has_value()) {
    if (std::optional<std::vector<uint32_t>> words = wordsOfEntry(**stored)) {
      vs11::SpirvResult hit;
      hit.words = std::move(*words);
      return hit;
    }
  }

  vs11::SpirvResult compiled = compileCounted(source, stage, name);
  if (!compiled.ok()) return compiled;
  Result<void> written = createCacheFolder(folder);
  if (written) written = writeFileAtomically(entry, entryOf(compiled.words));
  if (!written) noteUnwritableOnce(written.error());
  return compiled;
}

vs11::SpirvResult emitSpirvCached(const vs11::Program& program, const vs11::GlslOptions& options) {
  vs11::SpirvResult r;
  const vs11::GlslResult glsl = vs11::emitGlsl(program, options);
  if (!glsl.error.empty() || glsl.source.empty()) {
    r.error = "GLSL emission failed: " + (glsl.error.empty() ? std::string("no source") : glsl.error);
    return r;
  }
  r = compileGlslToSpirvCached(glsl.source, vs11::ShaderStage::Vertex);
  if (!r.error.empty()) {
    r.words.clear();
    r.error = "SPIR-V compilation failed: " + r.error;
  }
  return r;
}

uint64_t spirvCacheCompileCount() { return gCompileCount.load(); }

}  // namespace skinview::vsskin
