// glTF alpha modes and sides on the GPU (glTF 2.0, 3.9.4 and 3.9.5): MASK
// discards below the cutoff, BLEND composites back to front whatever the
// submesh order, a one-sided material's back faces are culled and a
// double-sided one's are drawn and lit from their own side; each draw gets
// the pipeline of its own flags; and goldens of a masked quad and of a
// double-sided plane seen from behind.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

#include "engine/render/mesh_renderer.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/render/material_test_meshes.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/static_mesh_still.hpp"

using namespace skinview;
using namespace skinview::testing::materials;

namespace {

constexpr glm::vec4 kGrey{0.5f, 0.5f, 0.5f, 1.0f};

image::Rgba8Image renderWith(const scene::Mesh& mesh, const shared::FrameUniforms& light, VkExtent2D size) {
  return renderFlat(mesh, size, light, kGrey);
}

glm::ivec4 at(const image::Rgba8Image& img, uint32_t x, uint32_t y) {
  const uint8_t* p = img.pixels.data() + (size_t{y} * img.width + x) * 4;
  return {p[0], p[1], p[2], p[3]};
}

bool near(glm::ivec4 a, glm::ivec4 b, int tolerance = 2) {
  for (int i = 0; i < 4; ++i) {
    if (std::abs(a[i] - b[i]) > tolerance) return false;
  }
  return true;
}

// A 4x4 nearest-filtered texture with one colour per column.
const std::array<Rgba, 4> kColumnColours = {
    Rgba{200, 30, 30, 255}, Rgba{30, 200, 30, 255}, Rgba{30, 30, 200, 255}, Rgba{200, 200, 30, 255}};
scene::Texture columnTexture() {
  scene::Texture columns = checker(4, kWhite, kWhite, nearestSampler());
  for (uint32_t j = 0; j < 4; ++j) {
    for (uint32_t i = 0; i < 4; ++i) setTexel(columns, i, j, kColumnColours[i]);
  }
  return columns;
}

// A quad at depth z (clip space, identity transforms) with one material.
void addQuadAt(scene::Mesh& mesh, glm::vec2 lo, glm::vec2 hi, float z, std::optional<uint32_t> material,
               bool reversed = false) {
  addQuad(mesh, lo, hi, {0, 0}, {1, 1}, glm::vec4(1.0f), material);
  for (size_t v = mesh.vertices.size() - 4; v < mesh.vertices.size(); ++v) mesh.vertices[v].position.z = z;
  if (reversed) std::swap(mesh.indices[mesh.indices.size() - 5], mesh.indices[mesh.indices.size() - 4]),
                std::swap(mesh.indices[mesh.indices.size() - 2], mesh.indices[mesh.indices.size() - 1]);
}

TEST(MaterialModes, MaskDiscardsFragmentsBelowTheCutoff) {
  SKINVIEW_REQUIRE_GPU(ctx);
  // 4x4 checker: even texels white and opaque, odd ones white with alpha 0.
  for (const auto& [mode, cutoff, holes] : {std::tuple{scene::AlphaMode::Mask, 0.5f, true},
                                            std::tuple{scene::AlphaMode::Mask, 0.0f, false},
                                            std::tuple{scene::AlphaMode::Opaque, 0.5f, false}}) {
    scene::Mesh mesh = texturedQuad(checker(4, kWhite, {255, 255, 255, 0}, nearestSampler()));
    auto library = std::make_shared<scene::MaterialLibrary>(*mesh.materials);
    library->materials[0].alphaMode = mode;
    library->materials[0].alphaCutoff = cutoff;
    mesh.materials = library;
    const image::Rgba8Image img = renderWith(mesh, flatLight(), {64, 64});
    ASSERT_EQ(img.width, 64u);
    for (uint32_t j = 0; j < 4; ++j) {
      for (uint32_t i = 0; i < 4; ++i) {
        const glm::ivec4 p = at(img, 8 + 16 * i, 8 + 16 * j);
        const bool hole = holes && (i + j) % 2 == 1;
        EXPECT_TRUE(near(p, hole ? glm::ivec4(128, 128, 128, 255) : glm::ivec4(255, 255, 255, 255)))
            << scene::alphaModeName(mode) << " cutoff " << cutoff << " texel " << i << "," << j << ": " << p.r;
      }
    }
  }
}

TEST(MaterialModes, BlendCompositesBackToFrontWhateverTheSubmeshOrder) {
  SKINVIEW_REQUIRE_GPU(ctx);
  // An opaque blue quad behind (z 0.8); red (z 0.2) and green (z 0.5) at
  // alpha 0.5 in front, overlapping everywhere. Back to front: blue, green,
  // red: 0.5 red + 0.25 green + 0.25 blue, written as is (UNORM).
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->materials.push_back({"blue", {0, 0, 1, 1}, std::nullopt});
  library->materials.push_back({"red", {1, 0, 0, 0.5f}, std::nullopt, scene::AlphaMode::Blend});
  library->materials.push_back({"green", {0, 1, 0, 0.5f}, std::nullopt, scene::AlphaMode::Blend});
  shared::FrameUniforms light = flatLight();
  light.cameraPosition = glm::vec4(0, 0, -2, 1);  // on the side of the small depths, the near ones
  std::vector<image::Rgba8Image> pictures;
  for (const std::vector<uint32_t>& order : {std::vector<uint32_t>{1, 2, 0}, std::vector<uint32_t>{0, 2, 1}}) {
    scene::Mesh mesh;
    mesh.materials = library;
    const float depth[3] = {0.8f, 0.2f, 0.5f};
    for (uint32_t m : order) addQuadAt(mesh, {-1, -1}, {1, 1}, depth[m], m);
    pictures.push_back(renderWith(mesh, light, {16, 16}));
    EXPECT_TRUE(near(at(pictures.back(), 8, 8), {128, 64, 64, 255}, 3)) << at(pictures.back(), 8, 8).r << " "
                                                                         << at(pictures.back(), 8, 8).g;
  }
  EXPECT_EQ(pictures[0].pixels, pictures[1].pixels);
}

// Each draw is drawn with the pipeline specialized for its own flags
// (MaterialPipelines), rebound as the flags alternate. Four quads side by
// side, lit (L) and KHR_materials_unlit (U) in turn, both with emissive
// (0, 0.5, 0): L has a black base, so it shows the emission alone, sRGB
// (0, 188, 0); U shows its base (0.5, 0, 0) alone, (188, 0, 0). L drawn as U
// would be black, U drawn as L (188, 188, 0).
TEST(MaterialModes, EachDrawIsSpecializedForItsOwnFlags) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto library = std::make_shared<scene::MaterialLibrary>();
  scene::Material lit{"lit", {0, 0, 0, 1}, std::nullopt};
  lit.emissiveFactor = {0.0f, 0.5f, 0.0f};
  scene::Material unlit{"unlit", {0.5f, 0, 0, 1}, std::nullopt};
  unlit.emissiveFactor = {0.0f, 0.5f, 0.0f};
  unlit.unlit = true;
  library->materials = {lit, unlit};
  scene::Mesh mesh;
  mesh.materials = library;
  for (uint32_t q = 0; q < 4; ++q) {
    const float x = -1.0f + 0.5f * static_cast<float>(q);
    addQuadAt(mesh, {x, -1}, {x + 0.5f, 1}, 0.5f, q % 2);
  }
  const image::Rgba8Image picture = renderWith(mesh, flatLight(), {32, 8});
  for (uint32_t q = 0; q < 4; ++q) {
    const glm::ivec4 p = at(picture, 4 + 8 * q, 4);
    const glm::ivec4 expected = q % 2 == 0 ? glm::ivec4{0, 188, 0, 255} : glm::ivec4{188, 0, 0, 255};
    EXPECT_TRUE(near(p, expected)) << "quad " << q << ": " << p.r << " " << p.g << " " << p.b;
  }
}

TEST(MaterialModes, BackFacesAreCulledUnlessDoubleSidedAndThenLitFromTheirSide) {
  SKINVIEW_REQUIRE_GPU(ctx);
  // Light toward -z (from the viewer's side, +z): a front face with normal +z
  // gets diffuse 1; a back face's flipped normal (-z) gets 0; no ambient.
  shared::FrameUniforms light = flatLight();
  light.lightColor = glm::vec4(1.0f);
  light.ambientSky = light.ambientGround = glm::vec4(0.0f);
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->materials.push_back({"one side", glm::vec4(1.0f), std::nullopt});
  library->materials.push_back({"two sides", glm::vec4(1.0f), std::nullopt, scene::AlphaMode::Opaque, 0.5f, true});
  auto quad = [&](uint32_t material, bool back) {
    scene::Mesh mesh;
    mesh.materials = library;
    addQuadAt(mesh, {-1, -1}, {1, 1}, 0.5f, material, back);
    return renderWith(mesh, light, {8, 8});
  };
  EXPECT_TRUE(near(at(quad(0, false), 4, 4), {255, 255, 255, 255})) << "a front face, lit";
  EXPECT_TRUE(near(at(quad(0, true), 4, 4), {128, 128, 128, 255})) << "a one-sided back face is culled";
  EXPECT_TRUE(near(at(quad(1, false), 4, 4), {255, 255, 255, 255})) << "a double-sided front face, lit";
  EXPECT_TRUE(near(at(quad(1, true), 4, 4), {0, 0, 0, 255})) << "a double-sided back face, lit from behind: dark";
}

// KHR_texture_transform: texture coordinates are (translation * rotation *
// scale) (u, v, 1). A 4x4 texture with a colour per column; the full-screen
// quad's pixel (8, 8) of 64x64 has uv (0.133, 0.133).
TEST(MaterialModes, TextureTransformMovesTheTextureCoordinates) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::Texture columns = columnTexture();
  const std::array<Rgba, 4>& colour = kColumnColours;
  auto sampleAt = [&](const glm::mat3& transform) {
    scene::Mesh mesh = texturedQuad(columns);
    auto library = std::make_shared<scene::MaterialLibrary>(*mesh.materials);
    library->materials[0].baseColorUvTransform = transform;
    mesh.materials = library;
    const image::Rgba8Image img = renderFlat(mesh, {64, 64});
    return at(img, 8, 8);
  };
  const auto expectColumn = [&](glm::ivec4 p, uint32_t column) {
    EXPECT_TRUE(near(p, {colour[column].r, colour[column].g, colour[column].b, 255})) << p.r << " " << p.g << " " << p.b;
  };
  expectColumn(sampleAt(glm::mat3(1.0f)), 0);
  // Offset (0.5, 0), scale 0.5: u' = 0.5 u + 0.5 = 0.566, column 2.
  expectColumn(sampleAt(glm::mat3(1, 0, 0, 0, 1, 0, 0.5f, 0, 1) * glm::mat3(0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 1)), 2);
  // Rotation by 90 degrees, then offset (1, 0): (u, v) -> (1 - v, u): u' = 0.867, column 3.
  expectColumn(sampleAt(glm::mat3(1, 0, 0, 0, 1, 0, 1, 0, 1) * glm::mat3(0, 1, 0, -1, 0, 0, 0, 0, 1)), 3);
}

// emissiveFactor adds to the lit colour: black under any light, emissive
// (0.5, 0, 0) linear comes out as sRGB 188 red.
TEST(MaterialModes, EmissiveFactorAddsLinearLight) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto library = std::make_shared<scene::MaterialLibrary>();
  scene::Material glowing{"glow", {0, 0, 0, 1}, std::nullopt};
  glowing.emissiveFactor = {0.5f, 0.0f, 0.0f};
  library->materials.push_back(glowing);
  scene::Mesh mesh;
  mesh.materials = library;
  addQuadAt(mesh, {-1, -1}, {1, 1}, 0.5f, 0u);
  EXPECT_TRUE(near(at(renderWith(mesh, flatLight(), {8, 8}), 4, 4), {188, 0, 0, 255}));
}

// The emissive texture, times emissiveFactor, is added: a black material
// whose emissive texture has a colour per column comes out as those sRGB
// colours (decoded, added, encoded) within 2/255, through its own transform.
TEST(MaterialModes, EmissiveTextureTimesFactorIsAdded) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::Texture columns = columnTexture();
  const std::array<Rgba, 4>& colour = kColumnColours;
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->textures.push_back(columns);
  scene::Material glowing{"glow", {0, 0, 0, 1}, std::nullopt};
  glowing.emissiveFactor = {1.0f, 1.0f, 1.0f};
  glowing.emissiveTexture = 0u;
  library->materials.push_back(glowing);
  scene::Mesh mesh;
  mesh.materials = library;
  addQuad(mesh, {-1, -1}, {1, 1}, {0, 0}, {1, 1}, glm::vec4(1.0f), 0u);
  const image::Rgba8Image plain = renderWith(mesh, flatLight(), {64, 64});
  for (uint32_t column = 0; column < 4; ++column) {
    const glm::ivec4 p = at(plain, 8 + 16 * column, 32);
    EXPECT_TRUE(near(p, {colour[column].r, colour[column].g, colour[column].b, 255})) << column << ": " << p.r << " " << p.g << " " << p.b;
  }
  // Offset (0.5, 0): pixel column 8 (u 0.133) samples u 0.633, texture column 2.
  library->materials[0].emissiveUvTransform = glm::mat3(1, 0, 0, 0, 1, 0, 0.5f, 0, 1);
  const glm::ivec4 moved = at(renderWith(mesh, flatLight(), {64, 64}), 8, 32);
  EXPECT_TRUE(near(moved, {colour[2].r, colour[2].g, colour[2].b, 255})) << moved.r << " " << moved.g << " " << moved.b;
  // Half the factor: linear half of each texel.
  library->materials[0].emissiveUvTransform = glm::mat3(1.0f);
  library->materials[0].emissiveFactor = {0.5f, 0.5f, 0.5f};
  const glm::ivec4 half = at(renderWith(mesh, flatLight(), {64, 64}), 8, 32);
  EXPECT_LT(half.r, colour[0].r - 30);
  EXPECT_GT(half.r, colour[0].r / 2);
}

// A plane in the xy plane facing +z, textured with a checker, seen from
// behind (azimuth 200 degrees), and a masked one seen from the front.
scene::Mesh planeMesh(scene::AlphaMode mode, bool doubleSided) {
  auto library = std::make_shared<scene::MaterialLibrary>();
  scene::Texture texture = checker(4, {230, 120, 40, 255}, {40, 90, 200, 0}, nearestSampler());
  setTexel(texture, 0, 0, {250, 230, 60, 255});
  library->textures.push_back(std::move(texture));
  library->materials.push_back({"plane", glm::vec4(1.0f), 0u, mode, 0.5f, doubleSided});
  scene::Mesh mesh;
  mesh.materials = library;
  addQuad(mesh, {-1, -1}, {1, 1}, {0, 0}, {1, 1}, glm::vec4(1.0f), 0u);
  return mesh;
}

TEST(MaterialModesGolden, DoubleSidedPlaneSeenFromBehind) {
  SKINVIEW_REQUIRE_GPU(ctx);
  skinview::testing::StaticStill still;
  still.size = {200, 150};
  still.azimuthDegrees = 200.0f;
  auto oneSided = skinview::testing::renderStaticMesh(ctx->device, planeMesh(scene::AlphaMode::Opaque, false), still);
  ASSERT_TRUE(oneSided) << oneSided.error();
  for (size_t i = 0; i < oneSided->pixels.size(); i += 4) {
    ASSERT_EQ(glm::ivec4(at(*oneSided, static_cast<uint32_t>(i / 4 % 200), static_cast<uint32_t>(i / 4 / 200))),
              glm::ivec4(at(*oneSided, 0, 0)))
        << "a one-sided plane seen from behind draws nothing";
  }
  auto twoSided = skinview::testing::renderStaticMesh(ctx->device, planeMesh(scene::AlphaMode::Opaque, true), still);
  ASSERT_TRUE(twoSided) << twoSided.error();
  EXPECT_NE(twoSided->pixels, oneSided->pixels);
  skinview::testing::expectMatchesGolden(*twoSided, ctx->device, "double_sided_plane_behind");
}

TEST(MaterialModesGolden, AlphaMaskedPlane) {
  SKINVIEW_REQUIRE_GPU(ctx);
  skinview::testing::StaticStill still;
  still.size = {200, 150};
  auto masked = skinview::testing::renderStaticMesh(ctx->device, planeMesh(scene::AlphaMode::Mask, false), still);
  ASSERT_TRUE(masked) << masked.error();
  skinview::testing::expectMatchesGolden(*masked, ctx->device, "alpha_mask_plane");
}

}  // namespace
