// readFileBounded (engine/util/text_file): the size caps on the shader inputs
// hold for files that are too big, for devices that never end, and the errors
// name the path. Also the loaders that use it (loadSkinningShader).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/util/text_file.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "vs11/preprocessor.hpp"

namespace skinview {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SKINVIEW_TEST_OUTPUT_DIR) / "bounded-read" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(FormatByteCount, UsesTheLargestExactBinaryUnit) {
  EXPECT_EQ(formatByteCount(1), "1 byte");
  EXPECT_EQ(formatByteCount(100), "100 bytes");
  EXPECT_EQ(formatByteCount(1536), "1536 bytes");
  EXPECT_EQ(formatByteCount(512u << 10), "512 KiB");
  EXPECT_EQ(formatByteCount(kMaxShaderFileBytes), "1 MiB");
  EXPECT_EQ(formatByteCount(uint64_t{2} << 30), "2 GiB");
}

TEST(ReadFileBounded, ReadsAFileUpToTheLimitExactly) {
  const fs::path dir = freshDir("exact");
  const std::string text(1000, 'x');
  Result<std::string> r = readFileBounded(writeFile(dir / "a.vsh", text), 1000, "shader files");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, text);
  Result<std::string> empty = readFileBounded(writeFile(dir / "empty.vsh", ""), 1000, "shader files");
  ASSERT_TRUE(empty) << empty.error();
  EXPECT_TRUE(empty->empty());
}

TEST(ReadFileBounded, OneBytePastTheLimitIsRefusedWithThePathAndTheLimit) {
  const fs::path dir = freshDir("over");
  const fs::path path = writeFile(dir / "big.vsh", std::string(1025, 'x'));
  Result<std::string> r = readFileBounded(path, 1024, "shader files");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), path.string() + ": 1025 bytes, larger than the 1 KiB limit for shader files");
}

TEST(ReadFileBounded, ADeviceThatNeverEndsIsCutAtTheLimit) {
  // /dev/zero has no size: only the bounded loop stops it.
  Result<std::string> r = readFileBounded("/dev/zero", 1u << 20, "shader files");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), "/dev/zero: larger than the 1 MiB limit for shader files");
}

TEST(ReadFileBounded, MissingFolderAndUnreadableAreNamed) {
  const fs::path dir = freshDir("errors");
  Result<std::string> missing = readFileBounded(dir / "nope.vsh", 100, "shader files");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), (dir / "nope.vsh").string() + ": no such file");
  Result<std::string> folder = readFileBounded(dir, 100, "shader files");
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error(), dir.string() + ": is a folder, not a file");
  if (::geteuid() != 0) {  // root reads anything
    const fs::path locked = writeFile(dir / "locked.vsh", "vs_1_1\n");
    fs::permissions(locked, fs::perms::none);
    Result<std::string> r = readFileBounded(locked, 100, "shader files");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), locked.string() + ": cannot open: Permission denied");
  }
}

TEST(ReadFileBounded, ALargeShaderIsRefusedByTheShaderLoader) {
  const fs::path dir = freshDir("loader");
  const fs::path path = dir / "huge.vsh";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string line = "; a comment line that pads the file out past the cap\n";
    for (uint64_t written = 0; written <= kMaxShaderFileBytes; written += line.size()) out << line;
  }
  Result<vsskin::SkinningShader> r = vsskin::loadSkinningShader(path, std::nullopt, 96);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find(path.string() + ": "), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("larger than the 1 MiB limit for shader files"), std::string::npos) << r.error();
}

TEST(ReadFileBounded, TheShaderFileCapIsTheFrontEndsOwn) {
  // Otherwise a file between the two caps would get vs11's message from one
  // command and ours from another.
  EXPECT_EQ(kMaxShaderFileBytes, vs11::PreprocessorOptions{}.maxFileBytes);
}

}  // namespace
}  // namespace skinview
