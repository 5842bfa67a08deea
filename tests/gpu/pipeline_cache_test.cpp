// The on-disk pipeline cache: header checks, files refused before the driver
// sees them, atomic saves, and the round trip on the real device; the app's
// load and save (skinview render) at the end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>

#include "engine/gpu/loader.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/gpu/pipeline.hpp"
#include "engine/gpu/pipeline_cache.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/run_process.hpp"
#include "vs11/spirv_backend.hpp"

using namespace skinview;
namespace fs = std::filesystem;
namespace support = skinview::testing;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SKINVIEW_TEST_OUTPUT_DIR) / "pipeline-cache" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeBytes(const fs::path& path, std::span<const std::byte> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path().filename());
  return files;
}

void putLittleEndian32(std::vector<std::byte>& data, size_t offset, uint32_t value) {
  for (size_t i = 0; i < 4; ++i) data[offset + i] = static_cast<std::byte>(value >> (8 * i));
}

// A header as a driver writes it, for `identity`.
std::vector<std::byte> headerFor(const gpu::PipelineCacheIdentity& identity) {
  std::vector<std::byte> data(32);
  putLittleEndian32(data, 0, 32);
  putLittleEndian32(data, 4, VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
  putLittleEndian32(data, 8, identity.vendorID);
  putLittleEndian32(data, 12, identity.deviceID);
  for (size_t i = 0; i < VK_UUID_SIZE; ++i) data[16 + i] = std::byte{identity.pipelineCacheUUID[i]};
  return data;
}

gpu::PipelineCacheIdentity sampleIdentity() {
  gpu::PipelineCacheIdentity identity;
  identity.vendorID = 0x10005;
  identity.deviceID = 0x1234;
  for (uint8_t i = 0; i < VK_UUID_SIZE; ++i) identity.pipelineCacheUUID[i] = static_cast<uint8_t>(0xa0 + i);
  return identity;
}

// A trivial pipeline through `cache`; throws VulkanError if the driver fails.
gpu::Pipeline makePipeline(const gpu::Device& device, VkPipelineCache cache) {
  static const vs11::SpirvResult vertex = vs11::compileGlslToSpirv(
      "#version 450\nvoid main() { gl_Position = vec4(float(gl_VertexIndex & 1), float(gl_VertexIndex >> 1), 0, 1); }\n",
      vs11::ShaderStage::Vertex, "cache-test.vert");
  static const vs11::SpirvResult fragment = vs11::compileGlslToSpirv(
      "#version 450\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1, 0, 0, 1); }\n",
      vs11::ShaderStage::Fragment, "cache-test.frag");
  EXPECT_TRUE(vertex.ok()) << vertex.error;
  EXPECT_TRUE(fragment.ok()) << fragment.error;
  static Result<gpu::OffscreenTarget> target = gpu::createOffscreenTarget(device, {4, 4});
  EXPECT_TRUE(target) << target.error();
  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  VkPipelineLayout rawLayout = VK_NULL_HANDLE;
  EXPECT_EQ(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &rawLayout), VK_SUCCESS);
  const gpu::PipelineLayout layout(device, rawLayout);

  gpu::GraphicsPipelineDesc desc;
  desc.layout = layout;
  desc.renderPass = target->renderPass();
  desc.vertexSpirv = vertex.words;
  desc.fragmentSpirv = fragment.words;
  desc.cache = cache;
  return gpu::createGraphicsPipeline(device, desc);
}

}  // namespace

TEST(PipelineCacheHeader, AcceptsItsOwnIdentityAndTrailingData) {
  const gpu::PipelineCacheIdentity identity = sampleIdentity();
  std::vector<std::byte> data = headerFor(identity);
  EXPECT_TRUE(gpu::validatePipelineCacheData(data, identity));
  data.resize(4096, std::byte{0x5a});  // the driver's own payload after the header
  EXPECT_TRUE(gpu::validatePipelineCacheData(data, identity));
}

struct HeaderCase {
  const char* name;
  std::function<void(std::vector<std::byte>&)> damage;
  const char* reason;  // part of the error
};

TEST(PipelineCacheHeader, RefusesEachMismatchNamingTheField) {
  const gpu::PipelineCacheIdentity identity = sampleIdentity();
  const std::vector<HeaderCase> cases = {
      {"wrong UUID", [](auto& d) { d[31] ^= std::byte{1}; }, "pipeline cache UUID"},
      {"wrong vendor", [](auto& d) { putLittleEndian32(d, 8, 0x10de); }, "vendor ID 0x000010de"},
      {"wrong device", [](auto& d) { putLittleEndian32(d, 12, 0x1235); }, "device ID 0x00001235"},
      {"header version 2", [](auto& d) { putLittleEndian32(d, 4, 2); }, "header version 2"},
      {"header size 16", [](auto& d) { putLittleEndian32(d, 0, 16); }, "header size 16"},
      {"header size past the end", [](auto& d) { putLittleEndian32(d, 0, 33); }, "header size 33"},
      {"truncated", [](auto& d) { d.resize(31); }, "31 bytes, shorter"},
      {"empty", [](auto& d) { d.clear(); }, "0 bytes, shorter"},
      {"big-endian header", [](auto& d) { std::swap(d[0], d[3]); }, "header size"},
  };
  for (const HeaderCase& c : cases) {
    std::vector<std::byte> data = headerFor(identity);
    c.damage(data);
    Result<void> valid = gpu::validatePipelineCacheData(data, identity);
    ASSERT_FALSE(valid) << c.name;
    EXPECT_NE(valid.error().find(c.reason), std::string::npos) << c.name << ": " << valid.error();
  }
}

TEST(PipelineCacheFile, NameHasVendorDeviceAndUuidInHex) {
  EXPECT_EQ(gpu::pipelineCacheFileName(sampleIdentity()),
            "pipeline-00010005-00001234-a0a1a2a3a4a5a6a7a8a9aaabacadaeaf.bin");
}

TEST(PipelineCacheFile, RoundTripsOnTheRealDevice) {
  SKINVIEW_REQUIRE_GPU(ctx);
  gpu::Device& device = ctx->device;
  ASSERT_NE(device.pipelineCache(), VK_NULL_HANDLE);
  gpu::Pipeline first = makePipeline(device, device.pipelineCache());
  EXPECT_TRUE(first);

  const fs::path dir = freshDir("round-trip") / "created" / "on-save";  // missing folders are created
  const fs::path file = gpu::pipelineCacheFilePath(device, dir);
  EXPECT_EQ(file.filename(), gpu::pipelineCacheFileName(device.pipelineCacheIdentity()));
  ASSERT_TRUE(gpu::savePipelineCacheFile(device, file));
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(filesIn(dir), std::vector<fs::path>{file.filename()}) << "no temporary file is left behind";

  Result<std::vector<std::byte>> read = gpu::readPipelineCacheFile(file, device.pipelineCacheIdentity());
  ASSERT_TRUE(read) << read.error();
  EXPECT_EQ(*read, gpu::pipelineCacheData(device, device.pipelineCache())) << "the file is the driver's data";
  EXPECT_GE(read->size(), 32u);

  Result<void> loaded = gpu::loadPipelineCacheFile(device, file);
  ASSERT_TRUE(loaded) << loaded.error();
  gpu::PipelineCache seeded = gpu::createPipelineCache(device, *read);
  EXPECT_TRUE(makePipeline(device, seeded));
  EXPECT_TRUE(makePipeline(device, device.pipelineCache()));
  // Saving again with nothing new leaves the file (and no temporaries) as it was.
  ASSERT_TRUE(gpu::savePipelineCacheFile(device, file));
  EXPECT_EQ(filesIn(dir), std::vector<fs::path>{file.filename()});
}

TEST(PipelineCacheFile, AMissingFileLoadsNothingAndIsNoError) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const fs::path file = freshDir("missing") / "pipeline-none.bin";
  EXPECT_TRUE(gpu::loadPipelineCacheFile(ctx->device, file));
  Result<std::vector<std::byte>> read = gpu::readPipelineCacheFile(file, ctx->device.pipelineCacheIdentity());
  ASSERT_TRUE(read);
  EXPECT_TRUE(read->empty());
}

TEST(PipelineCacheFile, BadFilesAreRefusedWithAReasonAndPipelinesStillWork) {
  SKINVIEW_REQUIRE_GPU(ctx);
  gpu::Device& device = ctx->device;
  const gpu::PipelineCacheIdentity identity = device.pipelineCacheIdentity();
  const fs::path dir = freshDir("bad-files");
  const fs::path file = gpu::pipelineCacheFilePath(device, dir);
  const std::vector<std::byte> before = gpu::pipelineCacheData(device, device.pipelineCache());

  std::mt19937 random(7);
  std::vector<std::byte> garbage(4096);
  for (std::byte& b : garbage) b = static_cast<std::byte>(random());
  std::vector<std::byte> otherUuid = headerFor(identity);
  otherUuid[16] ^= std::byte{0xff};
  std::vector<std::byte> otherVendor = headerFor(identity);
  putLittleEndian32(otherVendor, 8, identity.vendorID + 1);
  std::vector<std::byte> otherDevice = headerFor(identity);
  putLittleEndian32(otherDevice, 12, identity.deviceID + 1);
  std::vector<std::byte> otherVersion = headerFor(identity);
  putLittleEndian32(otherVersion, 4, 7);
  std::vector<std::byte> truncated = headerFor(identity);
  truncated.resize(20);

  const std::vector<std::pair<std::vector<std::byte>, const char*>> cases = {
      {otherUuid, "pipeline cache UUID"}, {otherVendor, "vendor ID"},  {otherDevice, "device ID"},
      {otherVersion, "header version 7"}, {truncated, "20 bytes"},     {{}, "0 bytes"},
      {garbage, "not this device's pipeline cache"}};
  for (const auto& [bytes, reason] : cases) {
    writeBytes(file, bytes);
    Result<void> loaded = gpu::loadPipelineCacheFile(device, file);
    ASSERT_FALSE(loaded) << reason;
    EXPECT_NE(loaded.error().find(file.string()), std::string::npos) << loaded.error();
    EXPECT_NE(loaded.error().find(reason), std::string::npos) << loaded.error();
    EXPECT_TRUE(makePipeline(device, device.pipelineCache())) << reason;
  }
  EXPECT_EQ(gpu::pipelineCacheData(device, device.pipelineCache()), before) << "nothing was merged";
}

TEST(PipelineCacheFile, AHugeFileIsRefusedUnread) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const fs::path file = freshDir("huge") / "pipeline-huge.bin";
  writeBytes(file, headerFor(ctx->device.pipelineCacheIdentity()));
  fs::resize_file(file, gpu::kMaxPipelineCacheFileBytes + 1);  // sparse: no disk space used
  Result<void> loaded = gpu::loadPipelineCacheFile(ctx->device, file);
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().find("more than the limit"), std::string::npos) << loaded.error();
  EXPECT_TRUE(makePipeline(ctx->device, ctx->device.pipelineCache()));
}

TEST(PipelineCacheFile, SavingWhereNoFolderCanBeIsAnErrorNamingIt) {
  SKINVIEW_REQUIRE_GPU(ctx);
  // A file where the folder should be: fails for root too, unlike permissions.
  const fs::path dir = freshDir("blocked");
  writeBytes(dir / "blocker", std::vector<std::byte>(4));
  const fs::path file = gpu::pipelineCacheFilePath(ctx->device, dir / "blocker" / "cache");
  Result<void> saved = gpu::savePipelineCacheFile(ctx->device, file);
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.error().find((dir / "blocker" / "cache").string()), std::string::npos) << saved.error();
  EXPECT_EQ(filesIn(dir), std::vector<fs::path>{"blocker"});
}

TEST(PipelineCacheFile, ConcurrentSavesNeverLeaveATornOrTemporaryFile) {
  const gpu::PipelineCacheIdentity identity = sampleIdentity();
  const fs::path dir = freshDir("concurrent");
  const fs::path file = dir / gpu::pipelineCacheFileName(identity);
  // Two payloads of different sizes written by forked writers while this
  // process reads: every read is one of them, whole.
  std::vector<std::byte> small = headerFor(identity);
  std::vector<std::byte> large = headerFor(identity);
  large.resize(1 << 20, std::byte{0x33});
  ASSERT_TRUE(gpu::writePipelineCacheFile(file, small, identity));
  std::vector<pid_t> writers;
  for (int w = 0; w < 2; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 0; i < 200; ++i) {
        const bool ok = gpu::writePipelineCacheFile(file, (i + w) % 2 ? large : small, identity).ok();
        if (!ok) ::_exit(1);
      }
      ::_exit(0);
    }
    writers.push_back(pid);
  }
  for (int i = 0; i < 300; ++i) {
    Result<std::vector<std::byte>> read = gpu::readPipelineCacheFile(file, identity);
    ASSERT_TRUE(read) << read.error();
    EXPECT_TRUE(*read == small || *read == large) << "a torn file of " << read->size() << " bytes";
  }
  for (pid_t pid : writers) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(filesIn(dir), std::vector<fs::path>{file.filename()});
}

// The app: skinview render loads the file of the device, saves it after
// success, notes a bad one, and --no-cache touches nothing.
TEST(PipelineCacheCli, RenderSavesTheFileAndNotesABadOne) {
  const fs::path cache = freshDir("cli-cache");
  const fs::path out = freshDir("cli-out") / "x.png";
  const std::map<std::string, std::string> env = {{"SKINVIEW_CACHE_DIR", cache.string()}};
  support::ProcessResult first = support::runProcess(
      {support::skinviewPath(), "render", "--size", "64x48", "--out", out.string()}, env);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(first.err, "");
  std::vector<fs::path> saved;
  for (const fs::path& f : filesIn(cache)) {
    if (f.string().starts_with("pipeline-")) saved.push_back(f);
  }
  ASSERT_EQ(saved.size(), 1u);
  EXPECT_EQ(saved[0].extension(), ".bin");

  std::vector<std::byte> original(32);
  std::ifstream(cache / saved[0], std::ios::binary).read(reinterpret_cast<char*>(original.data()), 32);

  writeBytes(cache / saved[0], std::vector<std::byte>(100, std::byte{0x42}));
  support::ProcessResult second = support::runProcess(
      {support::skinviewPath(), "render", "--size", "64x48", "--out", out.string()}, env);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_NE(second.err.find("note: ignoring the pipeline cache"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(saved[0].string()), std::string::npos) << second.err;
  // Saved again after the successful run: the driver's header replaces the garbage.
  std::vector<std::byte> header(32);
  std::ifstream(cache / saved[0], std::ios::binary).read(reinterpret_cast<char*>(header.data()), 32);
  EXPECT_EQ(header, original);
}

TEST(PipelineCacheCli, NoCacheAndOffWriteNothing) {
  const fs::path out = freshDir("cli-off-out") / "x.png";
  const fs::path cache = freshDir("cli-no-cache");
  support::ProcessResult flag = support::runProcess(
      {support::skinviewPath(), "--no-cache", "render", "--size", "64x48", "--out", out.string()},
      {{"SKINVIEW_CACHE_DIR", cache.string()}});
  ASSERT_EQ(flag.exitCode, 0) << flag.err;
  EXPECT_TRUE(filesIn(cache).empty());
  const fs::path home = freshDir("cli-off-home");
  support::ProcessResult off = support::runProcess(
      {support::skinviewPath(), "render", "--size", "64x48", "--out", out.string()},
      {{"SKINVIEW_CACHE_DIR", "off"}, {"HOME", home.string()}});
  ASSERT_EQ(off.exitCode, 0) << off.err;
  EXPECT_FALSE(fs::exists(home / ".cache" / "skinview")) << "the default folder is not used either";
  // Without SKINVIEW_CACHE_DIR, and with a relative XDG_CACHE_HOME (which the
  // XDG spec says to ignore), the default folder under HOME is the one used.
  // (env -u in argv: runProcess cannot unset a variable after setting others.)
  support::ProcessResult homeDefault = support::runProcess(
      {"env", "-u", "SKINVIEW_CACHE_DIR", support::skinviewPath(), "render", "--size", "64x48", "--out", out.string()},
      {{"HOME", home.string()}, {"XDG_CACHE_HOME", "relative/cache"}});
  ASSERT_EQ(homeDefault.exitCode, 0) << homeDefault.err;
  ASSERT_TRUE(fs::is_directory(home / ".cache" / "skinview"));
  EXPECT_FALSE(filesIn(home / ".cache" / "skinview").empty());
}
