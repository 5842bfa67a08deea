// gpu/texture (mip counts, the blit fallback reason, uploads, samplers), the
// glTF -> Vulkan sampler translation, and MeshRenderer's checks of submeshes
// and material libraries.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/texture.hpp"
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

TEST(Texture, MipChainNeedsBlitBothWaysAndLinearFiltering) {
  EXPECT_EQ(gpu::mipChainUnsupportedReason(kBlitFeatures), std::nullopt);
  EXPECT_EQ(gpu::mipChainUnsupportedReason(kBlitFeatures | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT), std::nullopt);
  const std::optional<std::string> noLinear =
      gpu::mipChainUnsupportedReason(kBlitFeatures & ~VkFormatFeatureFlags{VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT});
  ASSERT_TRUE(noLinear);
  EXPECT_NE(noLinear->find("no mipmaps"), std::string::npos) << *noLinear;
  EXPECT_NE(noLinear->find("SAMPLED_IMAGE_FILTER_LINEAR"), std::string::npos) << *noLinear;
  EXPECT_EQ(noLinear->find("BLIT_SRC"), std::string::npos) << "names only what is missing: " << *noLinear;
  const std::optional<std::string> none = gpu::mipChainUnsupportedReason(0);
  ASSERT_TRUE(none);
  EXPECT_NE(none->find("BLIT_SRC, BLIT_DST, SAMPLED_IMAGE_FILTER_LINEAR"), std::string::npos) << *none;
}

TEST(Texture, LavapipeCanBlitTheTextureFormat) {
  SKINVIEW_REQUIRE_GPU(ctx);
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(ctx->device.physical(), gpu::kTextureFormat, &properties);
  EXPECT_EQ(gpu::mipChainUnsupportedReason(properties.optimalTilingFeatures), std::nullopt)
      << "every mipmap test below would then test the fallback instead";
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
