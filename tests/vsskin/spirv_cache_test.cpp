// The SPIR-V cache (engine/vsskin/spirv_cache) and what it stands on: SHA-256,
// the cache folder rules, atomic cache files. Each test points
// SKINVIEW_CACHE_DIR at a folder of its own (CTest runs every test in its own
// process; the suite-wide value from tests/CMakeLists.txt is replaced).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/util/cache_dir.hpp"
#include "engine/util/cache_file.hpp"
#include "engine/util/sha256.hpp"
#include "engine/vsskin/spirv_cache.hpp"
#include "vs11/assemble.hpp"

namespace skinview {
namespace {

namespace fs = std::filesystem;

const std::string kVertex = "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p; }\n";
const std::string kOtherVertex = "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p * 2.0; }\n";

// A fresh cache folder for this test, made the process's SKINVIEW_CACHE_DIR.
fs::path useFreshCacheDir(const std::string& name) {
  const fs::path dir = fs::path(SKINVIEW_TEST_OUTPUT_DIR) / "spirv-cache" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  ::setenv("SKINVIEW_CACHE_DIR", dir.c_str(), 1);
  return dir;
}

fs::path entryPath(const fs::path& dir, const std::string& source, vs11::ShaderStage stage) {
  return dir / "spirv" / (vsskin::spirvCacheKey(source, stage) + ".spv");
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::string hexOf(std::string_view text) { return toHex(sha256(text)); }

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(hexOf(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hexOf("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the length no longer fits the first padded block.
  EXPECT_EQ(hexOf("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a', fed in uneven pieces across block boundaries.
  Sha256 hash;
  const std::string piece(997, 'a');
  size_t fed = 0;
  while (fed + piece.size() <= 1000000) {
    hash.update(piece);
    fed += piece.size();
  }
  hash.update(std::string(1000000 - fed, 'a'));
  const Sha256Digest digest = hash.digest();
  EXPECT_EQ(toHex(digest), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(CacheDir, FollowsSkinviewThenXdgThenHome) {
  auto resolve = [](std::optional<std::string> own, std::optional<std::string> xdg, std::optional<std::string> home) {
    return resolveCacheDir(CacheEnvironment{std::move(own), std::move(xdg), std::move(home)});
  };
  EXPECT_EQ(resolve("/tmp/c", "/x", "/h").path, fs::path("/tmp/c"));
  EXPECT_EQ(resolve(std::nullopt, "/x", "/h").path, fs::path("/x/skinview"));
  EXPECT_EQ(resolve(std::nullopt, std::nullopt, "/h").path, fs::path("/h/.cache/skinview"));
  // XDG: an empty or relative XDG_CACHE_HOME is ignored.
  EXPECT_EQ(resolve(std::nullopt, "", "/h").path, fs::path("/h/.cache/skinview"));
  EXPECT_EQ(resolve(std::nullopt, "relative/cache", "/h").path, fs::path("/h/.cache/skinview"));
  // A relative SKINVIEW_CACHE_DIR is ours: made absolute.
  EXPECT_EQ(resolve("rel", std::nullopt, "/h").path, (fs::current_path() / "rel").lexically_normal());
}

TEST(CacheDir, EmptyOrOffOrNoHomeMeansNoCacheWithAReason) {
  for (const char* off : {"", "off", "OFF"}) {
    const CacheDir dir = resolveCacheDir(CacheEnvironment{off, "/x", "/h"});
    EXPECT_FALSE(dir) << '"' << off << '"';
    EXPECT_NE(dir.reason.find("SKINVIEW_CACHE_DIR"), std::string::npos) << dir.reason;
  }
  const CacheDir none = resolveCacheDir(CacheEnvironment{std::nullopt, "relative", std::nullopt});
  EXPECT_FALSE(none);
  EXPECT_NE(none.reason.find("HOME"), std::string::npos) << none.reason;
  EXPECT_FALSE(resolveCacheDir(CacheEnvironment{std::nullopt, std::nullopt, "relative/home"}));
}

TEST(CacheDir, CreatingUnderAFileIsAnErrorNamingTheFolder) {
  const fs::path dir = useFreshCacheDir("create-under-file");
  writeAll(dir / "file", "x");
  Result<void> created = createCacheFolder(dir / "file" / "sub");
  ASSERT_FALSE(created);
  EXPECT_NE(created.error().find((dir / "file" / "sub").string()), std::string::npos) << created.error();
  EXPECT_TRUE(createCacheFolder(dir / "a" / "b"));
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
}

TEST(CacheFile, ReadsMissingAsNoFileAndRefusesOversize) {
  const fs::path dir = useFreshCacheDir("cache-file");
  auto missing = readCacheFile(dir / "none", 100);
  ASSERT_TRUE(missing) << missing.error();
  EXPECT_FALSE(missing->has_value());
  const std::vector<std::byte> bytes(10, std::byte{7});
  ASSERT_TRUE(writeFileAtomically(dir / "f", bytes));
  auto read = readCacheFile(dir / "f", 10);
  ASSERT_TRUE(read && read->has_value());
  EXPECT_EQ(**read, bytes);
  auto over = readCacheFile(dir / "f", 9);
  ASSERT_FALSE(over);
  EXPECT_NE(over.error().find("more than the limit of 9"), std::string::npos) << over.error();
  auto folder = readCacheFile(dir, 100);
  EXPECT_FALSE(folder) << "a folder is not a cache file";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "no temporary file left";
}

TEST(SpirvCache, AMissWritesTheEntryAndAHitSkipsGlslang) {
  const fs::path dir = useFreshCacheDir("miss-then-hit");
  const vs11::SpirvResult direct = vs11::compileGlslToSpirv(kVertex, vs11::ShaderStage::Vertex);
  ASSERT_TRUE(direct.ok()) << direct.error;

  const uint64_t before = vsskin::spirvCacheCompileCount();
  const vs11::SpirvResult miss = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex, "a.vert");
  ASSERT_TRUE(miss.ok()) << miss.error;
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1);
  EXPECT_EQ(miss.words, direct.words);
  const fs::path entry = entryPath(dir, kVertex, vs11::ShaderStage::Vertex);
  ASSERT_TRUE(fs::exists(entry));
  EXPECT_EQ(fs::file_size(entry), direct.words.size() * 4 + 32);  // the words, then their SHA-256
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "spirv"), fs::directory_iterator()), 1)
      << "the entry and nothing else (no temporary file)";

  // Another name: same words, same entry (the name is only for messages).
  const vs11::SpirvResult hit = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex, "b.vert");
  ASSERT_TRUE(hit.ok()) << hit.error;
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1) << "a hit does not call glslang";
  EXPECT_EQ(hit.words, direct.words);
}

TEST(SpirvCache, BadEntriesAreCompiledAgainAndRewritten) {
  const fs::path dir = useFreshCacheDir("bad-entries");
  const vs11::SpirvResult good = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex);
  ASSERT_TRUE(good.ok()) << good.error;
  const fs::path entry = entryPath(dir, kVertex, vs11::ShaderStage::Vertex);
  const std::string original = readAll(entry);
  ASSERT_GT(original.size(), 40u);

  std::string badMagic = original;
  badMagic[0] ^= 0x01;
  std::string byteSwapped = original;
  std::swap(byteSwapped[0], byteSwapped[3]);
  std::swap(byteSwapped[1], byteSwapped[2]);
  // Whole words cut at an instruction boundary: OpFunctionEnd, the last instruction, is gone.
  std::string lastInstructionCut = original.substr(0, original.size() - 4);
  std::string garbageWordCount = original;
  garbageWordCount[20 + 2] = '\xff';  // first instruction claims 0xffxx words
  garbageWordCount[20 + 3] = '\x7f';
  // Structurally still a module (an operand changed): only the digest tells.
  std::string flipped = original;
  flipped[(original.size() - 32) / 2] ^= 0x10;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bad magic", badMagic},
      {"byte-swapped", byteSwapped},
      {"not whole words", original.substr(0, original.size() - 3)},
      {"without OpFunctionEnd", lastInstructionCut},
      {"torn instruction", original.substr(0, 24)},  // OpCapability Shader is 2 words
      {"header only", original.substr(0, 20)},
      {"empty", ""},
      {"instruction past the end", garbageWordCount},
      {"a bit flipped inside an instruction", flipped},
      {"digest cut off", original.substr(0, original.size() - 32)},
  };
  for (const auto& [name, bytes] : cases) {
    writeAll(entry, bytes);
    const uint64_t before = vsskin::spirvCacheCompileCount();
    const vs11::SpirvResult again = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex);
    ASSERT_TRUE(again.ok()) << name << ": " << again.error;
    EXPECT_EQ(again.words, good.words) << name;
    EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1) << name << ": compiled again";
    EXPECT_EQ(readAll(entry), original) << name << ": rewritten";
  }
  // Over the size limit (sparse, no disk space): refused unread, rebuilt.
  writeAll(entry, original);
  fs::resize_file(entry, vsskin::kMaxSpirvCacheFileBytes + 4);
  const uint64_t before = vsskin::spirvCacheCompileCount();
  EXPECT_EQ(vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex).words, good.words);
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1);
  EXPECT_EQ(fs::file_size(entry), original.size());
}

TEST(SpirvCache, KeysDifferForSourceAndStageAndAreHex) {
  const std::string key = vsskin::spirvCacheKey(kVertex, vs11::ShaderStage::Vertex);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos) << key;
  EXPECT_EQ(vsskin::spirvCacheKey(kVertex, vs11::ShaderStage::Vertex), key) << "deterministic";
  EXPECT_NE(vsskin::spirvCacheKey(kOtherVertex, vs11::ShaderStage::Vertex), key);
  EXPECT_NE(vsskin::spirvCacheKey(kVertex, vs11::ShaderStage::Fragment), key);
  EXPECT_NE(vsskin::spirvCacheKey(kVertex + " ", vs11::ShaderStage::Vertex), key);

  const fs::path dir = useFreshCacheDir("two-sources");
  const uint64_t before = vsskin::spirvCacheCompileCount();
  const vs11::SpirvResult a = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex);
  const vs11::SpirvResult b = vsskin::compileGlslToSpirvCached(kOtherVertex, vs11::ShaderStage::Vertex);
  ASSERT_TRUE(a.ok() && b.ok()) << a.error << b.error;
  EXPECT_NE(a.words, b.words) << "the second source is not served the first's entry";
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "spirv"), fs::directory_iterator()), 2);
}

TEST(SpirvCache, FailedCompilesAreNotCached) {
  const fs::path dir = useFreshCacheDir("failures");
  const std::string broken = "#version 450\nvoid main() { gl_Position = undefined_name; }\n";
  for (int i = 0; i < 2; ++i) {
    const uint64_t before = vsskin::spirvCacheCompileCount();
    const vs11::SpirvResult r = vsskin::compileGlslToSpirvCached(broken, vs11::ShaderStage::Vertex, "broken.vert");
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("broken.vert"), std::string::npos) << r.error;
    EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1);
  }
  EXPECT_FALSE(fs::exists(entryPath(dir, broken, vs11::ShaderStage::Vertex)));
}

TEST(SpirvCache, AnUnwritableFolderStillCompilesWithOneNote) {
  const fs::path dir = useFreshCacheDir("unwritable");
  writeAll(dir / "blocker", "a file where the cache folder should be");
  ::setenv("SKINVIEW_CACHE_DIR", (dir / "blocker" / "cache").c_str(), 1);
  ::testing::internal::CaptureStderr();
  const uint64_t before = vsskin::spirvCacheCompileCount();
  const vs11::SpirvResult a = vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex);
  const vs11::SpirvResult b = vsskin::compileGlslToSpirvCached(kOtherVertex, vs11::ShaderStage::Vertex);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(a.ok()) << a.error;
  EXPECT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 2);
  const size_t note = err.find("note: compiled SPIR-V is not cached");
  ASSERT_NE(note, std::string::npos) << err;
  EXPECT_EQ(err.find("note:", note + 1), std::string::npos) << "one note per process: " << err;
  EXPECT_NE(err.find("blocker"), std::string::npos) << err;
}

TEST(SpirvCache, OffCompilesAndWritesNothing) {
  const fs::path dir = useFreshCacheDir("off");
  ::setenv("SKINVIEW_CACHE_DIR", "off", 1);
  const uint64_t before = vsskin::spirvCacheCompileCount();
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(vsskin::compileGlslToSpirvCached(kVertex, vs11::ShaderStage::Vertex).ok());
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 2);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(SpirvCache, EmitSpirvCachedMatchesEmitSpirvAndHits) {
  useFreshCacheDir("emit");
  const vs11::CompileResult compiled = vs11::compile("vs_1_1\ndcl_position v0\nm4x4 oPos, v0, c0\n");
  ASSERT_TRUE(compiled.ok()) << compiled.formatted();
  const vs11::SpirvResult direct = vs11::emitSpirv(compiled.program);
  ASSERT_TRUE(direct.ok()) << direct.error;
  const uint64_t before = vsskin::spirvCacheCompileCount();
  EXPECT_EQ(vsskin::emitSpirvCached(compiled.program).words, direct.words);
  EXPECT_EQ(vsskin::emitSpirvCached(compiled.program).words, direct.words);
  EXPECT_EQ(vsskin::spirvCacheCompileCount(), before + 1);
}

}  // namespace
}  // namespace skinview
