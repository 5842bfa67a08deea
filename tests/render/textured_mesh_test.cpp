// Materials on the GPU: base colour factor x texture x vertex colour per
// submesh, sampler filters and wraps, mipmaps, the default look, and a golden
// image of a textured cube.
//
// Most tests draw in "flat light" (ambient 1 from every side, no key light, no
// highlight), where mesh.frag writes the albedo unchanged, and a quad that
// fills clip space, so that pixel (x, y) of a W x H image samples texcoord
// ((x + 0.5) / W, (y + 0.5) / H) of a quad whose texcoords run 0..1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "engine/render/offscreen_render.hpp"
#include "tests/support/static_mesh_still.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/render/material_test_meshes.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

namespace {

using namespace skinview::testing::materials;

float srgbToLinear(uint8_t value) {
  const float c = static_cast<float>(value) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// What the UNORM target holds for linear value v: mesh.frag encodes it to
// sRGB exactly (IEC 61966-2-1), the target rounds it to 8 bits.
int encoded(float v) {
  const double c = std::clamp(static_cast<double>(v), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(s * 255.0));
}

// The pixel flat light gives for sRGB texel `texel` times linear `factor`.
glm::ivec3 expectedPixel(Rgba texel, glm::vec3 factor) {
  return {encoded(srgbToLinear(texel.r) * factor.r), encoded(srgbToLinear(texel.g) * factor.g),
          encoded(srgbToLinear(texel.b) * factor.b)};
}

glm::ivec3 pixel(const image::Rgba8Image& img, uint32_t x, uint32_t y) {
  const uint8_t* p = img.at(x, y);
  return {p[0], p[1], p[2]};
}

// The largest channel difference between two pixels.
int distance(glm::ivec3 a, glm::ivec3 b) {
  const glm::ivec3 d = glm::abs(a - b);
  return std::max({d.r, d.g, d.b});
}

bool sameColumn(const image::Rgba8Image& img, uint32_t xa, uint32_t xb) {
  for (uint32_t y = 0; y < img.height; ++y) {
    if (pixel(img, xa, y) != pixel(img, xb, y)) return false;
  }
  return true;
}

}  // namespace

// Two submeshes side by side over one 4x4 checker with a green first texel
// (left: texcoords u 0..0.5, right: 0.5..1), each with its own factor and
// vertex colour: every texel centre shows sRGB-decoded texel x factor x vertex
// colour, the first texel top left.
TEST(TexturedMesh, TexelCentresShowTextureTimesFactorTimesVertexColour) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->textures.push_back(checker(4, kWhite, kOrange, nearestSampler()));
  setTexel(library->textures[0], 0, 0, kGreen);
  const glm::vec4 leftFactor{1.0f, 1.0f, 1.0f, 1.0f};
  const glm::vec4 rightFactor{0.5f, 1.0f, 0.8f, 1.0f};
  library->materials.push_back({"left", leftFactor, 0u});
  library->materials.push_back({"right", rightFactor, 0u});
  const glm::vec4 leftColor{1.0f, 0.6f, 1.0f, 1.0f};
  const glm::vec4 rightColor{1.0f, 1.0f, 0.5f, 1.0f};
  scene::Mesh mesh;
  mesh.materials = library;
  addQuad(mesh, {-1, -1}, {0, 1}, {0.0f, 0.0f}, {0.5f, 1.0f}, leftColor, 0u);
  addQuad(mesh, {0, -1}, {1, 1}, {0.5f, 0.0f}, {1.0f, 1.0f}, rightColor, 1u);

  const image::Rgba8Image img = renderFlat(mesh, {64, 64});
  ASSERT_EQ(img.width, 64u);
  for (uint32_t j = 0; j < 4; ++j) {
    for (uint32_t i = 0; i < 4; ++i) {
      const Rgba texel = i == 0 && j == 0 ? kGreen : (i + j) % 2 == 0 ? kWhite : kOrange;
      const glm::vec3 factor = i < 2 ? glm::vec3(leftFactor * leftColor) : glm::vec3(rightFactor * rightColor);
      const glm::ivec3 expected = expectedPixel(texel, factor);
      const glm::ivec3 actual = pixel(img, 16 * i + 8, 16 * j + 8);
      EXPECT_LE(distance(actual, expected), 2)
          << "texel (" << i << ", " << j << "): got " << actual.r << " " << actual.g << " " << actual.b
          << ", expected " << expected.r << " " << expected.g << " " << expected.b;
    }
  }
  // The orange texel (1, 0) on the left: red 188 -> 0.503 linear, encoded
  // back to 188 (docs/rendering.md, "Colour spaces"); green 64 -> 0.0513
  // linear, times 0.6 from the vertex colour, 0.0308, encoded as 49.
  EXPECT_LE(distance(pixel(img, 24, 8), {188, 49, 0}), 2);
  EXPECT_EQ(img.at(24, 8)[3], 255) << "opaque output";
}

// NEAREST keeps a texel's colour up to its edge; LINEAR blends across it.
TEST(TexturedMesh, LinearMagnificationBlendsWhereNearestDoesNot) {
  SKINVIEW_REQUIRE_GPU(ctx);
  scene::TextureSampler linear = nearestSampler();
  linear.magFilter = linear.minFilter = scene::TextureFilter::Linear;
  const image::Rgba8Image nearestImg = renderFlat(texturedQuad(checker(4, kWhite, kBlack, nearestSampler())), {64, 64});
  const image::Rgba8Image linearImg = renderFlat(texturedQuad(checker(4, kWhite, kBlack, linear)), {64, 64});
  ASSERT_EQ(nearestImg.width, 64u);
  ASSERT_EQ(linearImg.width, 64u);
  // Pixel 15 of row 8 is the last one of white texel (0, 0); texel (1, 0) is black.
  EXPECT_EQ(pixel(nearestImg, 15, 8), glm::ivec3(255));
  EXPECT_EQ(pixel(nearestImg, 16, 8), glm::ivec3(0));
  // LINEAR there: u = 15.5 / 64 = 0.9688 texels, 0.4688 of the way to the
  // black texel's centre: linear 0.53, encoded to ~192.
  const glm::ivec3 blended = pixel(linearImg, 15, 8);
  EXPECT_LE(distance(blended, glm::ivec3(192)), 4) << blended.r;
  EXPECT_NE(nearestImg.pixels, linearImg.pixels);
}

// Texcoords u -1..2 over three 32-pixel columns: REPEAT shows the texture
// three times, CLAMP_TO_EDGE stretches its first and last texel columns, and
// MIRRORED_REPEAT shows it mirrored left and right of the middle.
TEST(TexturedMesh, RepeatClampAndMirrorDifferOutsideTheUnitSquare) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto renderWith = [](scene::TextureWrap wrap) {
    return renderFlat(texturedQuad(checker(4, kWhite, kOrange, nearestSampler(wrap)), {-1, 0}, {2, 1}), {96, 32});
  };
  const image::Rgba8Image repeat = renderWith(scene::TextureWrap::Repeat);
  const image::Rgba8Image clamp = renderWith(scene::TextureWrap::ClampToEdge);
  const image::Rgba8Image mirror = renderWith(scene::TextureWrap::MirroredRepeat);
  ASSERT_EQ(repeat.width, 96u);
  ASSERT_EQ(clamp.width, 96u);
  ASSERT_EQ(mirror.width, 96u);
  // The middle third (u in 0..1) is the same in all three.
  for (uint32_t x = 32; x < 64; ++x) {
    EXPECT_TRUE(sameColumn(repeat, x, x) && pixel(repeat, x, 4) == pixel(clamp, x, 4) &&
                pixel(repeat, x, 4) == pixel(mirror, x, 4))
        << "column " << x;
  }
  for (uint32_t x = 0; x < 32; ++x) {
    EXPECT_TRUE(sameColumn(repeat, x, x + 32)) << "REPEAT: column " << x << " repeats the texture";
    EXPECT_TRUE(sameColumn(clamp, x, 32)) << "CLAMP: column " << x << " is texel column 0";
    EXPECT_TRUE(sameColumn(clamp, 95 - x, 63)) << "CLAMP: column " << 95 - x << " is texel column 3";
    EXPECT_TRUE(sameColumn(mirror, x, 63 - x)) << "MIRRORED_REPEAT: column " << x << " mirrors the texture";
  }
  // Column 28 (u = -0.11): texel column 3 (orange in row 0) repeated, texel
  // column 0 (white in row 0) clamped, texel column 0 mirrored.
  EXPECT_NE(pixel(repeat, 28, 4), pixel(clamp, 28, 4));
  EXPECT_EQ(pixel(repeat, 28, 4), expectedPixel(kOrange, glm::vec3(1.0f)));
  EXPECT_EQ(pixel(clamp, 28, 4), glm::ivec3(255));
  EXPECT_EQ(pixel(mirror, 28, 4), glm::ivec3(255));
}

// A one-texel black/white checker of 64x64 seen at 8x8 pixels, shifted by
// half a texel so that every pixel centre falls on a texel centre. With the
// mip chain, level 3 (8x8) is sampled: every texel is the average of 8x8 black
// and white texels, 0.5 in linear light (encoded: ~188), which also shows
// that the blits averaged decoded values (averaging the sRGB codes would give
// 0.5 encoded, 0.21 linear, ~128 once encoded again). Without mips, even with linear minification,
// every pixel reads one texel of level 0: black or white.
TEST(TexturedMesh, MipmapsAverageInLinearLightAndTheirAbsenceAliases) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const glm::vec2 half{0.5f / 64.0f};
  scene::TextureSampler mipmapped;  // glTF defaults: linear, linear mipmaps, repeat
  scene::TextureSampler linearNoMips = mipmapped;
  linearNoMips.mipmapFilter = std::nullopt;
  auto renderWith = [&](scene::TextureSampler sampler) {
    return renderFlat(texturedQuad(checker(64, kWhite, kBlack, sampler), half, glm::vec2(1.0f) + half), {8, 8});
  };
  const image::Rgba8Image withMips = renderWith(mipmapped);
  const image::Rgba8Image withoutMips = renderWith(linearNoMips);
  ASSERT_EQ(withMips.width, 8u);
  ASSERT_EQ(withoutMips.width, 8u);
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      EXPECT_LE(distance(pixel(withMips, x, y), glm::ivec3(188)), 6) << "(" << x << ", " << y << ")";
      const glm::ivec3 p = pixel(withoutMips, x, y);
      EXPECT_TRUE(p == glm::ivec3(0) || p == glm::ivec3(255)) << "(" << x << ", " << y << "): " << p.r;
    }
  }
}

// The default look, three ways: no submeshes, one submesh without a material,
// and split submeshes without materials (with an unused library) give the
// same bytes.
TEST(TexturedMesh, SubmeshesWithoutMaterialKeepTheDefaultLook) {
  SKINVIEW_REQUIRE_GPU(ctx);
  skinview::testing::StaticStill options;
  options.size = {160, 120};
  const scene::Mesh plain = scene::makeStaticArmMesh();
  scene::Mesh one = plain;
  one.submeshes = {{0, static_cast<uint32_t>(plain.indices.size()), std::nullopt}};
  scene::Mesh split = plain;
  split.submeshes = {{0, 36, std::nullopt}, {36, static_cast<uint32_t>(plain.indices.size()) - 36, std::nullopt}};
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->textures.push_back(checker(4, kWhite, kOrange, {}));
  library->materials.push_back({"unused", glm::vec4(0.0f, 1.0f, 0.0f, 1.0f), 0u});
  split.materials = library;
  auto a = skinview::testing::renderStaticMesh(ctx->device, plain, options);
  auto b = skinview::testing::renderStaticMesh(ctx->device, one, options);
  auto c = skinview::testing::renderStaticMesh(ctx->device, split, options);
  ASSERT_TRUE(a && b && c);
  EXPECT_TRUE(a->pixels == b->pixels);
  EXPECT_TRUE(a->pixels == c->pixels);
}

namespace {

// A unit cube (side 1 about the origin) with texcoords 0..1 on every face (a
// 4x4 checker, its first texel yellow: top left as the face is seen) and
// three submeshes: +z and -z in material 0 (white checker, a vertical vertex
// colour gradient on +z), +x and -x in material 1 (the checker tinted by its
// factor), +y and -y without material (the default look, untextured).
scene::Mesh texturedCube() {
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->textures.push_back(checker(4, kWhite, {60, 160, 230, 255}, nearestSampler()));
  setTexel(library->textures[0], 0, 0, {255, 210, 0, 255});
  library->materials.push_back({"checker", glm::vec4(1.0f), 0u});
  library->materials.push_back({"tinted checker", glm::vec4(1.0f, 0.55f, 0.35f, 1.0f), 0u});
  scene::Mesh mesh;
  mesh.materials = library;

  struct Face {
    glm::vec3 normal, right, up;  // right x up = normal: counter-clockwise seen from outside
    glm::vec4 bottomColor, topColor;
  };
  const glm::vec4 white{1.0f};
  const Face faces[] = {
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, white, {1.0f, 0.35f, 0.35f, 1.0f}},
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, white, white},
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}, white, white},
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, white, white},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}, white, white},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}, white, white},
  };
  const std::optional<uint32_t> materialOfPair[] = {0u, 1u, std::nullopt};
  for (uint32_t pair = 0; pair < 3; ++pair) {
    const uint32_t first = static_cast<uint32_t>(mesh.indices.size());
    for (uint32_t k = 0; k < 2; ++k) {
      const Face& f = faces[2 * pair + k];
      const glm::vec3 c = 0.5f * f.normal;
      const glm::vec3 r = 0.5f * f.right;
      const glm::vec3 u = 0.5f * f.up;
      const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back({c - r - u, f.normal, {0, 1}, f.bottomColor});
      mesh.vertices.push_back({c + r - u, f.normal, {1, 1}, f.bottomColor});
      mesh.vertices.push_back({c + r + u, f.normal, {1, 0}, f.topColor});
      mesh.vertices.push_back({c - r + u, f.normal, {0, 0}, f.topColor});
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    mesh.submeshes.push_back({first, 12, materialOfPair[pair]});
  }
  return mesh;
}

}  // namespace

// Golden: the cube above, lit as the arm is (litFrameUniforms), auto-framed
// from 35 degrees left of the front and 20 above, 320x240: the lit faces +z
// (front, material 0), -x (left, material 1) and +y (top, default look).
TEST(TexturedMesh, CubeMatchesTheGoldenImage) {
  SKINVIEW_REQUIRE_GPU(ctx);
  skinview::testing::StaticStill options;
  options.size = {320, 240};
  options.azimuthDegrees = -35.0f;
  auto picture = skinview::testing::renderStaticMesh(ctx->device, texturedCube(), options);
  ASSERT_TRUE(picture) << picture.error();

  skinview::testing::expectMatchesGolden(*picture, ctx->device, "textured_cube");
}
