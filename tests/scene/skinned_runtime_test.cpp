// buildSkinnedRuntime's checks of what importers hand it (palette entries,
// vertex attributes, submeshes, materials, textures), each with the element
// named, and the palette indirection giving model(bone) * inverseBind.
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/chain_rig.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/worker_pool.hpp"
#include "tests/model/test_models.hpp"

namespace skinview::scene {
namespace {

struct BadCase {
  const char* name;
  std::function<void(SkinnedModel&)> breakIt;
  const char* message;
};

TEST(SkinnedRuntime, RefusesBrokenImportsNamingTheElement) {
  const BadCase cases[] = {
      {"palette bone", [](SkinnedModel& m) { m.palette = {{0, glm::mat4(1)}, {1, glm::mat4(1)}, {7, glm::mat4(1)}}; },
       "palette: entry 2 names bone 7"},
      {"palette nan", [](SkinnedModel& m) { m.palette.assign(3, {0, glm::mat4(std::nanf(""))}); },
       "palette: entry 0 has a non-finite inverse bind"},
      {"joint beyond palette", [](SkinnedModel& m) { m.palette = {{0, glm::mat4(1)}}; }, "vertex 1, influence 1: joint index 1 is out of range (the palette has 1 matrices)"},
      {"nan position", [](SkinnedModel& m) { m.mesh.vertices[1].position.y = INFINITY; }, "vertex 1 has a non-finite position"},
      {"nan normal", [](SkinnedModel& m) { m.mesh.vertices[2].normal.z = std::nanf(""); }, "vertex 2 has a non-finite normal"},
      {"zero normal", [](SkinnedModel& m) { m.mesh.vertices[0].normal = glm::vec3(0); }, "vertex 0 has a zero normal"},
      {"nan colour", [](SkinnedModel& m) { m.mesh.vertices[4].color.a = std::nanf(""); }, "vertex 4 has a non-finite colour"},
      {"submesh gap",
       [](SkinnedModel& m) { m.mesh.submeshes = {{0, 3, {}}, {6, static_cast<uint32_t>(m.mesh.indices.size() - 6), {}}}; },
       "submesh 1 covers indices 6.."},
      {"submesh short", [](SkinnedModel& m) { m.mesh.submeshes = {{0, 3, {}}}; }, "the submeshes cover 3 of"},
      {"material index",
       [](SkinnedModel& m) { m.mesh.submeshes = {{0, static_cast<uint32_t>(m.mesh.indices.size()), 2u}}; },
       "submesh 0 names material 2; the model has 0"},
      {"texture index",
       [](SkinnedModel& m) {
         Material material;
         material.baseColorTexture = 3;
         m.materials.materials.push_back(material);
       },
       "material 0 names texture 3"},
      {"texture bytes",
       [](SkinnedModel& m) {
         Texture t;
         t.name = "skin.png";
         t.width = 2;
         t.height = 2;
         t.rgba.resize(15);
         m.materials.textures.push_back(t);
       },
       "texture 0 (skin.png): 15 bytes for 2x2 RGBA"},
  };
  ASSERT_TRUE(buildSkinnedRuntime(testing::makeSmallModel())) << "the base model must be valid";
  for (const BadCase& c : cases) {
    SkinnedModel m = testing::makeSmallModel();
    c.breakIt(m);
    Result<SkinnedRuntime> r = buildSkinnedRuntime(m);
    ASSERT_FALSE(r) << c.name;
    EXPECT_NE(r.error().find(c.message), std::string::npos) << c.name << ": " << r.error();
  }
}

TEST(SkinnedRuntime, PaletteEntriesAreBoneTimesInverseBind) {
  SkinnedModel m = testing::makeSmallModel();
  const glm::mat4 shift = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -4.0f));
  // Entry j names bone 2 - j with its own inverse bind.
  m.palette = {{2, shift}, {1, glm::mat4(1.0f)}, {0, shift}};
  Result<SkinnedRuntime> r = buildSkinnedRuntime(m);
  ASSERT_TRUE(r) << r.error();
  auto model = sampleModelPose(*r, size_t{0}, 0.4f);
  auto palette = samplePalette(*r, size_t{0}, 0.4f);
  ASSERT_TRUE(model && palette);
  ASSERT_EQ(palette->size(), 3u);
  for (size_t j = 0; j < 3; ++j) {
    const glm::mat4 expected = (*model)[2 - j] * (j == 1 ? glm::mat4(1.0f) : shift);
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ((*palette)[j][c][k], expected[c][k]) << j;
    }
  }
}

// The framing bounds over a pool are the one-thread bounds exactly: the
// camera, and so every picture, depends on them.
TEST(FramingBounds, APoolGivesTheOneThreadBoundsExactly) {
  for (const size_t vertices : {size_t{5000}, size_t{150000}}) {
    Result<SkinnedRuntime> chain = buildSkinnedRuntime(makeChainRigWithVertices(64, vertices));
    ASSERT_TRUE(chain) << chain.error();
    Result<Bounds> serial = framingBounds(*chain, size_t{0});
    ASSERT_TRUE(serial) << serial.error();
    for (unsigned threads : {2u, 3u}) {
      WorkerPool pool(threads);
      Result<Bounds> parallel = framingBounds(*chain, size_t{0}, &pool);
      ASSERT_TRUE(parallel) << parallel.error();
      EXPECT_EQ(parallel->min, serial->min) << vertices << " vertices, " << threads << " threads";
      EXPECT_EQ(parallel->max, serial->max) << vertices << " vertices, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace skinview::scene

namespace skinview {

TEST(MaterialLibrary, WithoutTexturePixelsKeepsAllButThePixels) {
  scene::MaterialLibrary library;
  scene::Material material;
  material.name = "skin";
  material.baseColorTexture = 1u;
  library.materials.push_back(material);
  for (uint32_t t = 0; t < 2; ++t) {
    scene::Texture texture;
    texture.name = "texture " + std::to_string(t);
    texture.width = 4 + t;
    texture.height = 2;
    texture.rgba.assign(size_t{texture.width} * texture.height * 4, static_cast<uint8_t>(10 + t));
    texture.sampler.wrapS = scene::TextureWrap::MirroredRepeat;
    texture.sampler.mipmapFilter = std::nullopt;
    library.textures.push_back(texture);
  }
  const scene::MaterialLibrary before = library;

  const std::shared_ptr<const scene::MaterialLibrary> bare = scene::withoutTexturePixels(library);
  ASSERT_EQ(bare->materials.size(), 1u);
  EXPECT_EQ(bare->materials[0].name, "skin");
  EXPECT_EQ(bare->materials[0].baseColorTexture, 1u);
  ASSERT_EQ(bare->textures.size(), 2u);
  for (size_t t = 0; t < 2; ++t) {
    const scene::Texture& texture = bare->textures[t];
    EXPECT_EQ(texture.name, before.textures[t].name);
    EXPECT_EQ(texture.width, before.textures[t].width);
    EXPECT_EQ(texture.height, before.textures[t].height);
    EXPECT_TRUE(texture.rgba.empty());
    EXPECT_EQ(texture.sampler.wrapS, scene::TextureWrap::MirroredRepeat);
    EXPECT_FALSE(texture.sampler.mipmapFilter.has_value());
    // The original is untouched: its last owner frees the pixels.
    EXPECT_EQ(library.textures[t].rgba, before.textures[t].rgba);
  }
}

}  // namespace skinview
