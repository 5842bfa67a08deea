// glTF materials and textures the shared models do not exercise, each on a
// small document built by the test (tests/model/gltf_test_support.hpp): an
// external PNG with its sampler, alpha modes and sides, KHR_texture_transform,
// texture coordinate sets and the emissive texture, emissive strength, an
// unsupported extension in use, an image that does not decode. Expected values
// come from the numbers written into each document, not from the loader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/image/png_io.hpp"
#include "engine/model/gltf_loader.hpp"
#include "tests/model/gltf_small_documents.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

// Two texels, red and half-transparent blue, written as the PNG `file`.
image::Rgba8Image twoTexelPng(const std::filesystem::path& file) {
  image::Rgba8Image png(2, 1);
  png.pixels = {255, 0, 0, 255, 0, 0, 255, 128};
  EXPECT_TRUE(image::writePng(file, png, {}));
  return png;
}

// One triangle with texture coordinates and material 0, and the image `uri`
// (image 0); the caller adds samplers, textures and materials.
Builder texturedTriangle(const std::string& uri) {
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const size_t uv = b.addFloats({0, 0, 1, 0, 0, 1}, "VEC2");
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}},
                                                                 {"material", 0}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}}});
  b.doc["images"] = Json::array({{{"uri", uri}}});
  return b;
}

// A material whose base colour texture is a PNG file beside the .gltf, with a
// NEAREST / CLAMP_TO_EDGE sampler: the texels arrive as RGBA in file order,
// with the sampler's modes; the factor is kept.
TEST(GltfFeatures, ExternalPngTextureWithItsSampler) {
  const std::filesystem::path dir = freshDir();
  const image::Rgba8Image png = twoTexelPng(dir / "tex.png");
  Builder b = texturedTriangle("tex.png");
  b.doc["samplers"] = Json::array({{{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33648}}});
  b.doc["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
  b.doc["materials"] = Json::array({{{"name", "painted"},
                                     {"pbrMetallicRoughness",
                                      {{"baseColorFactor", {0.5, 1, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}}}});
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  auto m = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->materials.materials.size(), 1u);
  const scene::Material& material = m->materials.materials[0];
  EXPECT_EQ(material.name, "painted");
  EXPECT_EQ(material.baseColorFactor, glm::vec4(0.5f, 1, 1, 1));
  ASSERT_TRUE(material.baseColorTexture);
  const scene::Texture& t = m->materials.textures.at(*material.baseColorTexture);
  EXPECT_EQ(t.name, "tex.png");
  EXPECT_EQ(t.width, 2u);
  EXPECT_EQ(t.height, 1u);
  EXPECT_EQ(t.rgba, png.pixels);
  EXPECT_EQ(t.sampler.magFilter, scene::TextureFilter::Nearest);
  EXPECT_FALSE(t.sampler.mipmapFilter) << "plain NEAREST minification has no mipmaps";
  EXPECT_EQ(t.sampler.wrapS, scene::TextureWrap::ClampToEdge);
  EXPECT_EQ(t.sampler.wrapT, scene::TextureWrap::MirroredRepeat);
  ASSERT_EQ(m->mesh.submeshes.size(), 1u);
  EXPECT_EQ(m->mesh.submeshes[0].material, 0u);
  EXPECT_EQ(m->mesh.vertices[1].texcoord, glm::vec2(1, 0));
}

// One image behind two textures of different samplers: each texture has all
// of the image's texels (the importer moves an image's pixels into the last
// texture that reads it, and copies them for the others), with its own
// sampler.
TEST(GltfFeatures, TwoTexturesOfOneImageBothHaveItsTexels) {
  const std::filesystem::path dir = freshDir();
  const image::Rgba8Image png = twoTexelPng(dir / "tex.png");
  Builder b = texturedTriangle("tex.png");
  b.doc["samplers"] = Json::array({{{"wrapS", 33071}}, {{"wrapS", 33648}}});
  b.doc["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}, {{"source", 0}, {"sampler", 1}}});
  b.doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                                    {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}});
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  auto m = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->materials.materials.size(), 2u);
  ASSERT_EQ(m->materials.textures.size(), 2u);
  const scene::Texture& first = m->materials.textures.at(m->materials.materials[0].baseColorTexture.value());
  const scene::Texture& second = m->materials.textures.at(m->materials.materials[1].baseColorTexture.value());
  EXPECT_EQ(first.rgba, png.pixels);
  EXPECT_EQ(second.rgba, png.pixels);
  EXPECT_EQ(first.sampler.wrapS, scene::TextureWrap::ClampToEdge);
  EXPECT_EQ(second.sampler.wrapS, scene::TextureWrap::MirroredRepeat);
}

TEST(GltfFeatures, AlphaModesCutoffAndSidesAreRead) {
  Builder b;
  addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}, {"material", 0}});
  b.doc["materials"] = Json::array({{{"name", "opaque"}},
                                    {{"name", "cards"}, {"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"doubleSided", true},
                                     {"normalTexture", {{"index", 0}}}},
                                    {{"name", "glass"}, {"alphaMode", "BLEND"}, {"emissiveFactor", {0.25, 0.5, 0}}},
                                    {{"name", "default cutoff"}, {"alphaMode", "MASK"}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<scene::Material>& mats = m->materials.materials;
  ASSERT_EQ(mats.size(), 4u);
  EXPECT_EQ(mats[0].alphaMode, scene::AlphaMode::Opaque);
  EXPECT_FALSE(mats[0].doubleSided);
  EXPECT_EQ(mats[1].alphaMode, scene::AlphaMode::Mask);
  EXPECT_FLOAT_EQ(mats[1].alphaCutoff, 0.3f);
  EXPECT_TRUE(mats[1].doubleSided);
  EXPECT_EQ(mats[2].alphaMode, scene::AlphaMode::Blend);
  EXPECT_FLOAT_EQ(mats[3].alphaCutoff, 0.5f) << "glTF's default cutoff";
  EXPECT_EQ(mats[2].emissiveFactor, glm::vec3(0.25f, 0.5f, 0.0f));
  EXPECT_CONTAINS(allNotes(*m), "normalTexture is not drawn: skinview draws the base colour and emission (materials[1] has one)");
  b.doc["materials"][1]["alphaMode"] = "CUTOUT";
  auto badMode = load(b);
  ASSERT_FALSE(badMode);
  EXPECT_CONTAINS(badMode.error(), "materials[1].alphaMode: 'CUTOUT' is not OPAQUE, MASK or BLEND");
  b.doc["materials"][1]["alphaMode"] = "MASK";
  b.doc["materials"][1]["alphaCutoff"] = -1;
  auto badCutoff = load(b);
  ASSERT_FALSE(badCutoff);
  EXPECT_CONTAINS(badCutoff.error(), "materials[1].alphaCutoff: -1.000000 is not a finite number >= 0");
}

TEST(GltfFeatures, TextureTransformIsReadAsOneMatrix) {
  const std::filesystem::path dir = freshDir();
  image::Rgba8Image png(1, 1);
  png.pixels = {255, 255, 255, 255};
  ASSERT_TRUE(image::writePng(dir / "tex.png", png, {}));
  Builder b;
  addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}, {"material", 0}});
  b.doc["images"] = Json::array({{{"uri", "tex.png"}}});
  b.doc["textures"] = Json::array({{{"source", 0}}});
  const double half = 1.5707963267948966;
  b.doc["materials"] = Json::array({{{"pbrMetallicRoughness",
                                      {{"baseColorTexture",
                                        {{"index", 0},
                                         {"extensions", {{"KHR_texture_transform",
                                                          {{"offset", {1, 0}}, {"rotation", half}, {"scale", {2, 3}}, {"texCoord", 1}}}}}}}}}}});
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  auto m = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(m) << m.error();
  // T(1, 0) R(90) S(2, 3): (u, v) -> (1 - 3 v, 2 u).
  const glm::mat3& t = m->materials.materials[0].baseColorUvTransform;
  const glm::vec3 uv = t * glm::vec3(0.25f, 0.5f, 1.0f);
  EXPECT_NEAR(uv.x, 1.0f - 1.5f, 1e-6f);
  EXPECT_NEAR(uv.y, 0.5f, 1e-6f);
  // The transform's texCoord overrides the textureInfo's: the material samples
  // TEXCOORD_1, which this primitive lacks.
  EXPECT_EQ(m->materials.materials[0].texCoordSet, 1u);
  EXPECT_CONTAINS(allNotes(*m), "meshes[0].primitives[0]: its material samples TEXCOORD_1, which the primitive does not "
                                "have; its texture coordinates are 0");
  b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"]["offset"] = {1};
  writeText(dir / "bad.gltf", gltfText(b.doc, b.bin));
  auto bad = model::loadGltfModel(dir / "bad.gltf");
  ASSERT_FALSE(bad);
  EXPECT_CONTAINS(bad.error(), "baseColorTexture.extensions.KHR_texture_transform.offset: expected two numbers");
}

// texCoord: each vertex gets the set its material's textures sample; the
// emissive texture is read with its own transform, and samples the base
// colour's set when the two differ (with a note).
TEST(GltfFeatures, TexCoordSetsAndTheEmissiveTexture) {
  const std::filesystem::path dir = freshDir();
  image::Rgba8Image png(1, 1);
  png.pixels = {255, 128, 0, 255};
  ASSERT_TRUE(image::writePng(dir / "tex.png", png, {}));
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const size_t uv0 = b.addFloats({0, 0, 1, 0, 0, 1}, "VEC2");
  const size_t uv1 = b.addFloats({0.5, 0.25, 0.75, 0.25, 0.5, 0.75}, "VEC2");
  Json primitives = Json::array();
  for (int material = 0; material < 3; ++material) {
    primitives.push_back({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}}}, {"material", material}});
  }
  b.doc["meshes"] = Json::array({{{"primitives", primitives}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}}});
  b.doc["images"] = Json::array({{{"uri", "tex.png"}}});
  b.doc["textures"] = Json::array({{{"source", 0}}});
  Json base1 = {{"name", "base on set 1"}};
  base1["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}, {"texCoord", 1}};
  Json glow1 = {{"name", "glow on set 1"}, {"emissiveFactor", {1, 1, 1}}};
  glow1["emissiveTexture"] = {{"index", 0}, {"texCoord", 1}};
  glow1["emissiveTexture"]["extensions"]["KHR_texture_transform"]["offset"] = {0.5, 0};
  Json twoSets = {{"name", "two sets"}};
  twoSets["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  twoSets["emissiveTexture"] = {{"index", 0}, {"texCoord", 1}};
  b.doc["materials"] = Json::array({base1, glow1, twoSets});
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  auto m = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(m) << m.error();
  const std::vector<scene::Material>& mats = m->materials.materials;
  ASSERT_EQ(mats.size(), 3u);
  EXPECT_EQ(mats[0].texCoordSet, 1u);
  EXPECT_FALSE(mats[0].emissiveTexture);
  EXPECT_EQ(mats[1].texCoordSet, 1u);
  EXPECT_FALSE(mats[1].baseColorTexture);
  ASSERT_TRUE(mats[1].emissiveTexture);
  EXPECT_EQ(*mats[1].emissiveTexture, 0u) << "one texture, loaded once";
  EXPECT_EQ(m->materials.textures.size(), 1u);
  EXPECT_EQ((mats[1].emissiveUvTransform * glm::vec3(0.25f, 0.5f, 1.0f)), glm::vec3(0.75f, 0.5f, 1.0f));
  EXPECT_EQ(mats[2].texCoordSet, 0u);
  EXPECT_TRUE(mats[2].emissiveTexture && mats[2].baseColorTexture);
  EXPECT_CONTAINS(allNotes(*m), "materials[2]'s emissive texture uses TEXCOORD_1 and its base colour TEXCOORD_0; both "
                                "sample TEXCOORD_0");
  // Three primitives of three vertices: sets 1, 1, 0.
  ASSERT_EQ(m->mesh.vertices.size(), 9u);
  EXPECT_EQ(m->mesh.vertices[1].texcoord, glm::vec2(0.75f, 0.25f));
  EXPECT_EQ(m->mesh.vertices[4].texcoord, glm::vec2(0.75f, 0.25f));
  EXPECT_EQ(m->mesh.vertices[7].texcoord, glm::vec2(1.0f, 0.0f));
  b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 40;
  writeText(dir / "bad.gltf", gltfText(b.doc, b.bin));
  auto bad = model::loadGltfModel(dir / "bad.gltf");
  ASSERT_FALSE(bad);
  EXPECT_CONTAINS(bad.error(), "materials[0].pbrMetallicRoughness.baseColorTexture.texCoord: 40 is not a TEXCOORD_n set (0..31)");
}

// An extension used but not required is noted when skinview does not read
// it (what it adds is not drawn), never when it does.
TEST(GltfFeatures, AnUnsupportedExtensionInUseIsANote) {
  Builder b;
  addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}});
  b.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing", "KHR_texture_transform", "KHR_materials_emissive_strength"};
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_CONTAINS(allNotes(*m), "uses the extension EXT_mesh_gpu_instancing, which skinview does not support; what it "
                                "adds is not drawn");
  EXPECT_EQ(allNotes(*m).find("KHR_texture_transform"), std::string::npos) << allNotes(*m);
  EXPECT_EQ(allNotes(*m).find("KHR_materials_emissive_strength"), std::string::npos) << allNotes(*m);
}

// KHR_materials_emissive_strength scales the emissive factor; numbers must
// be finite as the 32-bit floats the renderer uses.
TEST(GltfFeatures, EmissiveStrengthScalesTheFactorAndFloatsMustBeFinite) {
  Builder b;
  addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}, {"material", 0}});
  b.doc["materials"] = Json::array({{{"emissiveFactor", {0.5, 0.25, 0}},
                                     {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->materials.materials[0].emissiveFactor, glm::vec3(2.0f, 1.0f, 0.0f));
  b.doc["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = -1;
  auto negative = load(b);
  ASSERT_FALSE(negative);
  EXPECT_CONTAINS(negative.error(), "materials[0].extensions.KHR_materials_emissive_strength.emissiveStrength: not a "
                                    "finite number >= 0");
  b.doc["materials"][0].erase("extensions");
  b.doc["materials"][0]["emissiveFactor"] = {1e39, 0, 0};
  auto huge = load(b);
  ASSERT_FALSE(huge);
  EXPECT_CONTAINS(huge.error(), "materials[0].emissiveFactor[0]: not a finite number >= 0 (as a 32-bit float)");
}

// An image that is not a decodable picture is a note, not a failure.
TEST(GltfFeatures, UndecodableImageIsANote) {
  const std::filesystem::path dir = freshDir();
  writeText(dir / "broken.png", "not a png at all");
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}, {"material", 0}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}}});
  b.doc["images"] = Json::array({{{"uri", "broken.png"}}});
  b.doc["textures"] = Json::array({{{"source", 0}}});
  b.doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  auto m = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(m) << m.error();
  EXPECT_FALSE(m->materials.materials.at(0).baseColorTexture);
  EXPECT_CONTAINS(allNotes(*m), "images[0]");
}

}  // namespace
}  // namespace skinview::testing::gltf
