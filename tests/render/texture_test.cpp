// gpu/texture (mip counts, the mipmap fallback reason, uploads, samplers, the
// CPU's mip levels against lavapipe's own linear blit), the
// glTF -> Vulkan sampler translation, and MeshRenderer's checks of submeshes
// and material libraries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/image/mip_chain.hpp"
#include "engine/render/mesh_renderer.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

namespace {

constexpr VkFormatFeatureFlags kBlitFeatures = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                               VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;

std::vector<uint8_t> greyTexels(uint32_t width, uint32_t height) {
  return std::vector<uint8_t>(size_t{width} * height * 4, 128);
}

scene::Mesh oneTriangle() {
  scene::Mesh mesh;
  mesh.vertices = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

// The message of the std::invalid_argument that MeshRenderer::create throws
// for `mesh`, or "" when it throws none.
std::string createError(const scene::Mesh& mesh) {
  gpu::GpuContext* ctx = skinview::testing::gpuContext();
  if (ctx == nullptr) return "no GPU";
  auto target = render::OffscreenRenderer::create(ctx->device, {8, 8});
  if (!target) return target.error();
  try {
    render::MeshRenderer::create(ctx->device, target->target().renderPass(), mesh);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Texture, FullMipChainGoesDownToOneTexel) {
  EXPECT_EQ(gpu::fullMipLevelCount({1, 1}), 1u);
  EXPECT_EQ(gpu::fullMipLevelCount({2, 2}), 2u);
  EXPECT_EQ(gpu::fullMipLevelCount({4, 4}), 3u);
  EXPECT_EQ(gpu::fullMipLevelCount({64, 64}), 7u);
  EXPECT_EQ(gpu::fullMipLevelCount({64, 1}), 7u) << "the longer side counts";
  EXPECT_EQ(gpu::fullMipLevelCount({5, 3}), 3u) << "5 -> 2 -> 1";
  EXPECT_EQ(gpu::fullMipLevelCount({4096, 300}), 13u);
}

TEST(Texture, MipChainNeedsLinearFilteringOnly) {
  // The levels are made on the CPU and copied: no blit features needed.
  EXPECT_EQ(gpu::mipChainUnsupportedReason(VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT), std::nullopt);
  EXPECT_EQ(gpu::mipChainUnsupportedReason(kBlitFeatures), std::nullopt);
  const std::optional<std::string> noLinear =
      gpu::mipChainUnsupportedReason(kBlitFeatures & ~VkFormatFeatureFlags{VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT});
  ASSERT_TRUE(noLinear);
  EXPECT_NE(noLinear->find("no mipmaps"), std::string::npos) << *noLinear;
  EXPECT_NE(noLinear->find("SAMPLED_IMAGE_FILTER_LINEAR"), std::string::npos) << *noLinear;
}

TEST(Texture, LavapipeCanFilterTheTextureFormat) {
  SKINVIEW_REQUIRE_GPU(ctx);
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(ctx->device.physical(), gpu::kTextureFormat, &properties);
  EXPECT_EQ(gpu::mipChainUnsupportedReason(properties.optimalTilingFeatures), std::nullopt)
      << "every mipmap test below would then test the fallback instead";
}

namespace {

// A whole-image transition between two transfers (or from nothing).
void toLayout(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess,
              VkAccessFlags dstAccess) {
  gpu::recordImageTransition(cmd, image, {from, to, VK_PIPELINE_STAGE_TRANSFER_BIT, srcAccess,
                                          VK_PIPELINE_STAGE_TRANSFER_BIT, dstAccess});
}

// What vkCmdBlitImage with VK_FILTER_LINEAR makes of `texels` (sw x sh,
// _SRGB) at dw x dh: the reference the CPU's mip levels are made to match.
std::vector<uint8_t> blitOnTheDevice(const gpu::Device& device, const std::vector<uint8_t>& texels, VkExtent2D from,
                                     VkExtent2D to) {
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  gpu::ImageResource src = gpu::createImage(device, {from, gpu::kTextureFormat, usage});
  gpu::ImageResource dst = gpu::createImage(device, {to, gpu::kTextureFormat, usage});
  gpu::BufferResource up = gpu::createBuffer(device, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             gpu::MemoryUse::HostVisible);
  const size_t outBytes = size_t{to.width} * to.height * 4;
  gpu::BufferResource down = gpu::createBuffer(device, outBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               gpu::MemoryUse::HostVisible);
  std::memcpy(up.mapped, texels.data(), texels.size());
  gpu::CommandPool pool = gpu::createCommandPool(device);
  VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, pool);
  gpu::beginOneTimeCommands(cmd);
  toLayout(cmd, src.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
           VK_ACCESS_TRANSFER_WRITE_BIT);
  toLayout(cmd, dst.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
           VK_ACCESS_TRANSFER_WRITE_BIT);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {from.width, from.height, 1};
  vkCmdCopyBufferToImage(cmd, up.buffer, src.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  toLayout(cmd, src.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
           VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {static_cast<int32_t>(from.width), static_cast<int32_t>(from.height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {static_cast<int32_t>(to.width), static_cast<int32_t>(to.height), 1};
  vkCmdBlitImage(cmd, src.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &blit, VK_FILTER_LINEAR);
  toLayout(cmd, dst.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
           VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  copy.imageExtent = {to.width, to.height, 1};
  vkCmdCopyImageToBuffer(cmd, dst.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, down.buffer, 1, &copy);
  gpu::recordHostReadBarrier(cmd, down.buffer);
  VK_CHECK(vkEndCommandBuffer(cmd));
  gpu::Fence fence = gpu::createFence(device);
  gpu::submitAndWait(device, cmd, fence);
  const auto* bytes = static_cast<const uint8_t*>(down.mapped);
  return std::vector<uint8_t>(bytes, bytes + outBytes);
}

}  // namespace

TEST(Texture, CpuMipLevelsMatchTheDevicesLinearBlit) {
  SKINVIEW_REQUIRE_GPU(ctx);
  uint32_t state = 12345;
  const auto random = [&] { return static_cast<uint8_t>((state = state * 1664525u + 1013904223u) >> 24); };
  // Exact halvings, odd sides (5 -> 2, 7 -> 3: true bilinear weights), a side
  // that stays 1, and the size of a real texture's first level.
  for (const auto& [from, to] : {std::pair<VkExtent2D, VkExtent2D>{{64, 16}, {32, 8}}, {{5, 3}, {2, 1}}, {{7, 7}, {3, 3}},
                                 {{1, 9}, {1, 4}}, {{1024, 1024}, {512, 512}}}) {
    std::vector<uint8_t> texels(size_t{from.width} * from.height * 4);
    for (uint8_t& t : texels) t = random();
    const std::vector<uint8_t> device = blitOnTheDevice(ctx->device, texels, from, to);
    std::vector<uint8_t> cpu(device.size());
    image::downsampleSrgb(texels.data(), from.width, from.height, cpu.data(), to.width, to.height);
    int worst = 0;
    size_t differing = 0;
    for (size_t i = 0; i < cpu.size(); ++i) {
      const int d = std::abs(int{cpu[i]} - int{device[i]});
      worst = std::max(worst, d);
      differing += d != 0;
    }
    // Within one step everywhere: lavapipe converts sRGB at a lower precision
    // and rounds elsewhere (about a tenth of the channels differ by one).
    EXPECT_LE(worst, 1) << from.width << "x" << from.height << " -> " << to.width << "x" << to.height;
    EXPECT_LE(differing, cpu.size() * 15 / 100) << "more than 15 % of the channels off by one at " << from.width << "x"
                                                << from.height;
  }
}

TEST(Texture, UploadMakesTheRequestedLevels) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::vector<uint8_t> big = greyTexels(64, 16);
  const std::vector<uint8_t> odd = greyTexels(5, 3);
  const std::vector<uint8_t> small = greyTexels(1, 1);
  const gpu::TextureSource sources[] = {
      {"big", {64, 16}, big, true},
      {"big, no mips", {64, 16}, big, false},
      {"odd", {5, 3}, odd, true},
      {"one texel", {1, 1}, small, true},
  };
  std::vector<gpu::TextureImage> textures = gpu::uploadTextures(ctx->device, sources);
  ASSERT_EQ(textures.size(), 4u);
  EXPECT_EQ(textures[0].mipLevels, 7u);
  EXPECT_EQ(textures[1].mipLevels, 1u);
  EXPECT_EQ(textures[2].mipLevels, 3u);
  EXPECT_EQ(textures[3].mipLevels, 1u);
  for (const gpu::TextureImage& t : textures) {
    EXPECT_TRUE(t.image && t.view && t.memory);
    EXPECT_EQ(t.mipFallbackReason, "");
  }
  EXPECT_EQ(textures[2].extent.width, 5u);
  EXPECT_EQ(textures[2].extent.height, 3u);
  EXPECT_TRUE(gpu::uploadTextures(ctx->device, {}).empty());
}

namespace {

// Every level of `t` read back from the device, level 0 first.
std::vector<std::vector<uint8_t>> readLevels(const gpu::Device& device, const gpu::TextureImage& t) {
  std::vector<std::vector<uint8_t>> out;
  for (uint32_t level = 0; level < t.mipLevels; ++level) {
    const uint32_t w = std::max(1u, t.extent.width >> level), h = std::max(1u, t.extent.height >> level);
    const size_t bytes = size_t{w} * h * 4;
    gpu::BufferResource down =
        gpu::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::HostVisible);
    gpu::CommandPool pool = gpu::createCommandPool(device);
    VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, pool);
    gpu::beginOneTimeCommands(cmd);
    const gpu::ImageTransition toSource{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                        VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,   0,
                                        VK_PIPELINE_STAGE_TRANSFER_BIT,          VK_ACCESS_TRANSFER_READ_BIT,
                                        level,                                   1};
    gpu::recordImageTransition(cmd, t.image, toSource);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    copy.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, down.buffer, 1, &copy);
    const gpu::ImageTransition back{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                    VK_PIPELINE_STAGE_TRANSFER_BIT,         0,
                                    VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,  VK_ACCESS_SHADER_READ_BIT,
                                    level,                                  1};
    gpu::recordImageTransition(cmd, t.image, back);
    gpu::recordHostReadBarrier(cmd, down.buffer);
    VK_CHECK(vkEndCommandBuffer(cmd));
    gpu::Fence fence = gpu::createFence(device);
    gpu::submitAndWait(device, cmd, fence);
    const auto* at = static_cast<const uint8_t*>(down.mapped);
    out.emplace_back(at, at + bytes);
  }
  return out;
}

}  // namespace

// However the textures are batched (one staging buffer for all, one each, or
// two and one) and threaded, every level of every image holds the same bytes.
TEST(Texture, BatchedAndThreadedUploadsGiveTheSameLevels) {
  SKINVIEW_REQUIRE_GPU(ctx);
  uint32_t state = 99;
  const auto random = [&] { return static_cast<uint8_t>((state = state * 1664525u + 1013904223u) >> 24); };
  const VkExtent2D sizes[] = {{64, 32}, {33, 17}, {128, 128}};
  std::vector<std::vector<uint8_t>> texels;
  for (const VkExtent2D& e : sizes) {
    texels.emplace_back(size_t{e.width} * e.height * 4);
    for (uint8_t& t : texels.back()) t = random();
  }
  const gpu::TextureSource sources[] = {{"a", sizes[0], texels[0], true},
                                        {"b", sizes[1], texels[1], true},
                                        {"c", sizes[2], texels[2], false}};
  const auto levelsOf = [&](WorkerPool* pool, VkDeviceSize budget) {
    std::vector<std::vector<std::vector<uint8_t>>> all;
    for (const gpu::TextureImage& t : gpu::uploadTextures(ctx->device, sources, pool, budget)) {
      all.push_back(readLevels(ctx->device, t));
    }
    return all;
  };
  const auto together = levelsOf(nullptr, gpu::kTextureStagingBudget);
  ASSERT_EQ(together.size(), 3u);
  EXPECT_EQ(together[0].size(), 7u);
  EXPECT_EQ(together[2].size(), 1u);
  EXPECT_EQ(together[0][0], texels[0]) << "level 0 is the source";
  EXPECT_EQ(together[2][0], texels[2]);
  WorkerPool pool(3);
  EXPECT_EQ(levelsOf(&pool, 1), together) << "one batch per texture, on three threads";
  const VkDeviceSize firstTwo = image::mipChainBytes(image::mipLevels(64, 32, true)) +
                                image::mipChainBytes(image::mipLevels(33, 17, true));
  EXPECT_EQ(levelsOf(&pool, firstTwo), together) << "two, then one";
  EXPECT_EQ(levelsOf(nullptr, 1), together) << "one each, on the caller";
}

TEST(Texture, UploadRefusesABadSizeOrByteCountNamingTheTexture) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::vector<uint8_t> texels = greyTexels(4, 4);
  const gpu::TextureSource shortData[] = {{"short.png", {4, 5}, texels, false}};
  EXPECT_THROW(
      {
        try {
          gpu::uploadTextures(ctx->device, shortData);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("texture 'short.png'"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("expected 80"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  const gpu::TextureSource empty[] = {{"empty", {0, 4}, {}, false}};
  EXPECT_THROW(gpu::uploadTextures(ctx->device, empty), std::invalid_argument);
  const uint32_t tooWide = ctx->device.limits().maxImageDimension2D + 1;
  const gpu::TextureSource wide[] = {{"wide", {tooWide, 1}, {}, false}};
  EXPECT_THROW(gpu::uploadTextures(ctx->device, wide), std::invalid_argument);
}

TEST(Texture, SamplersAreMadeForEveryFilterAndWrap) {
  SKINVIEW_REQUIRE_GPU(ctx);
  gpu::SamplerDesc desc;
  for (VkFilter filter : {VK_FILTER_NEAREST, VK_FILTER_LINEAR}) {
    for (VkSamplerAddressMode wrap : {VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                      VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT}) {
      desc.magFilter = desc.minFilter = filter;
      desc.addressU = desc.addressV = wrap;
      desc.mipmapMode = std::nullopt;
      EXPECT_TRUE(gpu::createSampler(ctx->device, desc));
      desc.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
      EXPECT_TRUE(gpu::createSampler(ctx->device, desc));
    }
  }
}

TEST(SamplerDesc, TranslatesGltfSamplers) {
  const gpu::SamplerDesc defaults = render::samplerDesc(scene::TextureSampler{});
  EXPECT_EQ(defaults.magFilter, VK_FILTER_LINEAR);
  EXPECT_EQ(defaults.minFilter, VK_FILTER_LINEAR);
  EXPECT_EQ(defaults.mipmapMode, VK_SAMPLER_MIPMAP_MODE_LINEAR);
  EXPECT_EQ(defaults.addressU, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  EXPECT_EQ(defaults.addressV, VK_SAMPLER_ADDRESS_MODE_REPEAT);

  scene::TextureSampler s;
  s.magFilter = scene::TextureFilter::Nearest;
  s.minFilter = scene::TextureFilter::Linear;
  s.mipmapFilter = scene::TextureFilter::Nearest;
  s.wrapS = scene::TextureWrap::ClampToEdge;
  s.wrapT = scene::TextureWrap::MirroredRepeat;
  const gpu::SamplerDesc d = render::samplerDesc(s);
  EXPECT_EQ(d.magFilter, VK_FILTER_NEAREST);
  EXPECT_EQ(d.minFilter, VK_FILTER_LINEAR);
  EXPECT_EQ(d.mipmapMode, VK_SAMPLER_MIPMAP_MODE_NEAREST);
  EXPECT_EQ(d.addressU, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE) << "S is U";
  EXPECT_EQ(d.addressV, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT) << "T is V";

  s.mipmapFilter = std::nullopt;
  EXPECT_EQ(render::samplerDesc(s).mipmapMode, std::nullopt);
}

TEST(MeshRendererMaterials, RefusesASubmeshOutsideTheIndexList) {
  scene::Mesh mesh = oneTriangle();
  mesh.submeshes = {{0, 3, std::nullopt}};
  EXPECT_EQ(createError(mesh), "");
  mesh.submeshes = {{1, 3, std::nullopt}};
  EXPECT_NE(createError(mesh).find("submesh 0 draws indices 1..4 of 3"), std::string::npos) << createError(mesh);
  mesh.submeshes = {{0, 3, std::nullopt}, {0xffffffffu, 3, std::nullopt}};
  EXPECT_NE(createError(mesh).find("submesh 1"), std::string::npos) << "no 32-bit wrap-around";
}

TEST(MeshRendererMaterials, RefusesAMaterialOrTextureTheLibraryLacks) {
  scene::Mesh mesh = oneTriangle();
  mesh.submeshes = {{0, 3, 0u}};
  EXPECT_NE(createError(mesh).find("no material library"), std::string::npos) << createError(mesh);

  auto library = std::make_shared<scene::MaterialLibrary>();
  library->materials.push_back({"skin", glm::vec4(1.0f), std::nullopt});
  mesh.materials = library;
  EXPECT_EQ(createError(mesh), "");
  mesh.submeshes = {{0, 3, 1u}};
  EXPECT_NE(createError(mesh).find("names material 1 of 1"), std::string::npos) << createError(mesh);

  mesh.submeshes = {{0, 3, 0u}};
  library->materials[0].baseColorTexture = 0u;
  EXPECT_NE(createError(mesh).find("material 0 ('skin') names texture 0 of 0"), std::string::npos)
      << createError(mesh);

  library->textures.push_back({"broken.png", 2, 2, std::vector<uint8_t>(15, 0), {}});
  EXPECT_NE(createError(mesh).find("texture 'broken.png'"), std::string::npos) << createError(mesh);
  library->textures[0].rgba.resize(16, 255);
  EXPECT_EQ(createError(mesh), "");
}

TEST(MeshRendererMaterials, OneDrawPerNonEmptySubmesh) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto target = render::OffscreenRenderer::create(ctx->device, {8, 8});
  ASSERT_TRUE(target) << target.error();
  scene::Mesh mesh = scene::makeStaticArmMesh();
  const uint32_t n = static_cast<uint32_t>(mesh.indices.size());
  EXPECT_EQ(render::MeshRenderer::create(ctx->device, target->target().renderPass(), mesh).drawCount(), 1u);
  mesh.submeshes = {{0, 30, std::nullopt}, {30, 0, std::nullopt}, {30, n - 30, std::nullopt}};
  render::MeshRenderer r = render::MeshRenderer::create(ctx->device, target->target().renderPass(), mesh);
  EXPECT_EQ(r.drawCount(), 2u);
  EXPECT_TRUE(r.notes().empty());
}
