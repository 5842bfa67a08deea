// The glTF importer's resource limits (GltfLimits, docs/limits.md): claims of
// 2^31 vertices are refused at once and in bounded memory, and each cap
// refuses, with a message naming the file, the element and the limit, a
// document just over it (small caps set through GltfLoadOptions::limits, so
// no test writes large files).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/image/png_io.hpp"
#include "engine/model/gltf_loader.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

namespace fs = std::filesystem;
using model::GltfLoadOptions;
using model::loadGltfModel;

fs::path writeDoc(const Builder& b, const std::string& name = "doc.gltf") {
  const fs::path path = freshDir() / name;
  writeText(path, gltfText(b.doc, b.bin));
  return path;
}

Result<scene::SkinnedModel> load(const Builder& b, const GltfLoadOptions& options = {}) {
  return loadGltfModel(writeDoc(b), options);
}

void expectRefused(const Result<scene::SkinnedModel>& m, const std::vector<std::string>& parts) {
  ASSERT_FALSE(m) << "loaded although over a limit";
  EXPECT_CONTAINS(m.error(), "doc.gltf: ");
  for (const std::string& part : parts) EXPECT_CONTAINS(m.error(), part);
}

long peakRssKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// Loads `b` (as .gltf and as .glb), which claims 2^31 elements somewhere, and
// checks that it is refused naming `parts`, within a second and without the
// process's peak memory growing by more than 64 MiB (2^31 VEC3 floats alone
// would be 24 GiB; tinygltf and we must both refuse before allocating).
void expectHugeClaimRefusedCheaply(const Builder& b, const std::vector<std::string>& parts) {
  const fs::path dir = freshDir();
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  writeBytes(dir / "doc.glb", glbBytes(b.doc, b.bin));
  for (const char* name : {"doc.gltf", "doc.glb"}) {
    SCOPED_TRACE(name);
    const long before = peakRssKiB();
    const auto start = std::chrono::steady_clock::now();
    Result<scene::SkinnedModel> m = loadGltfModel(dir / name);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(m) << "a claim of 2^31 elements loaded";
    EXPECT_CONTAINS(m.error(), std::string(name) + ": ");
    for (const std::string& part : parts) EXPECT_CONTAINS(m.error(), part);
    EXPECT_LT(seconds, 1.0);
    EXPECT_LT(peakRssKiB() - before, 64 * 1024) << "KiB of peak memory growth";
  }
}

constexpr uint64_t k2To31 = 2147483648ull;

TEST(GltfLimits, TwoToThe31VerticesOnATinyBufferAreRefused) {
  Builder b = triangleDocument();
  b.doc["accessors"][0]["count"] = k2To31;  // POSITION, over a 36-byte view
  b.doc["accessors"][0].erase("min");
  b.doc["accessors"][0].erase("max");
  expectHugeClaimRefusedCheaply(b, {"accessors[0] (meshes[0].primitives[0] POSITION): count 2147483648 is over the limit of 16777216 elements"});
}

TEST(GltfLimits, TwoToThe31VerticesOnASparseAccessorWithoutABufferViewAreRefused) {
  Builder b = triangleDocument();
  const uint32_t index = 0;
  const size_t indexView = b.addView(&index, sizeof(index));
  const float value[3] = {1, 2, 3};
  const size_t valueView = b.addView(value, sizeof(value));
  b.doc["accessors"][0] = {{"componentType", 5126},
                           {"count", k2To31},
                           {"type", "VEC3"},
                           {"sparse",
                            {{"count", 1},
                             {"indices", {{"bufferView", indexView}, {"componentType", 5125}}},
                             {"values", {{"bufferView", valueView}}}}}};
  expectHugeClaimRefusedCheaply(b, {"accessors[0]", "count 2147483648 is over the limit of 16777216 elements"});
}

TEST(GltfLimits, SparseCountOf2To31IsRefused) {
  Builder b = triangleDocument();
  const uint32_t index = 0;
  const size_t indexView = b.addView(&index, sizeof(index));
  const size_t valueView = b.addView(std::vector<float>{1, 2, 3}.data(), 12);
  b.doc["accessors"][0]["sparse"] = {{"count", k2To31},
                                     {"indices", {{"bufferView", indexView}, {"componentType", 5125}}},
                                     {"values", {{"bufferView", valueView}}}};
  expectHugeClaimRefusedCheaply(b, {"accessors[0]", "sparse: count"});
}

// 2^24 MAT4s (at the element limit) are 2^28 components, over the component limit.
TEST(GltfLimits, AccessorComponentsAreCapped) {
  Builder b = triangleDocument();
  const size_t joints = b.addUint8({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t weights = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
  b.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = weights;
  b.doc["nodes"][0]["skin"] = 0;
  b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 1u << 24}, {"type", "MAT4"}});
  b.doc["skins"] = Json::array({{{"joints", {0}}, {"inverseBindMatrices", b.doc["accessors"].size() - 1}}});
  expectRefused(load(b), {"skins[0].inverseBindMatrices", "268435456 components, over the limit of 67108864"});
}

TEST(GltfLimits, VerticesAreCappedOverThePrimitives) {
  Builder b = triangleDocument();
  b.doc["nodes"].push_back({{"mesh", 0}});  // the mesh twice: 6 vertices
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  GltfLoadOptions options;
  options.limits.maxVertices = 5;
  expectRefused(load(b, options), {"meshes[0].primitives[0]", "more than 5 vertices, the limit"});
  options.limits.maxVertices = 6;
  ASSERT_TRUE(load(b, options));
}

// Primitives that are read and then skipped (a strip of two indices has no
// triangle) count too, so that reusing one accessor cannot go on for ever.
TEST(GltfLimits, SkippedPrimitivesCountTowardsTheVertexLimit) {
  Builder b = triangleDocument();
  const size_t twoIndices = b.addUint16({0, 1}, "SCALAR");
  Json strip = {{"attributes", {{"POSITION", 0}}}, {"indices", twoIndices}, {"mode", 5}};
  b.doc["meshes"][0]["primitives"] = Json::array({strip, strip, strip, {{"attributes", {{"POSITION", 0}}}}});
  GltfLoadOptions options;
  options.limits.maxVertices = 11;  // 4 x 3 read
  expectRefused(load(b, options), {"meshes[0].primitives[3]", "more than 11 vertices"});
  options.limits.maxVertices = 12;
  ASSERT_TRUE(load(b, options));
}

TEST(GltfLimits, IndicesAreCappedBeforeAStripIsExpanded) {
  Builder b = triangleDocument();
  const size_t strip = b.addUint16({0, 1, 2, 0, 1, 2}, "SCALAR");  // 4 triangles, 12 indices
  b.doc["meshes"][0]["primitives"][0]["indices"] = strip;
  b.doc["meshes"][0]["primitives"][0]["mode"] = 5;
  GltfLoadOptions options;
  options.limits.maxIndices = 11;
  expectRefused(load(b, options), {"meshes[0].primitives[0]", "more than 11 indices, the limit"});
}

TEST(GltfLimits, DecodedAccessorDataIsCappedAcrossReads) {
  Builder b = triangleDocument();
  for (int i = 0; i < 4; ++i) b.doc["nodes"].push_back({{"mesh", 0}});  // POSITION read 5 times: 45 components
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2, 3, 4}}}});
  GltfLoadOptions options;
  options.limits.maxDecodedComponents = 44;
  expectRefused(load(b, options), {"accessors[0]", "more than 44 components, the limit (an accessor read again counts again)"});
  options.limits.maxDecodedComponents = 45;
  ASSERT_TRUE(load(b, options));
}

Builder animatedTriangle(int animations) {
  Builder b = triangleDocument();
  const size_t times = b.addFloats({0, 1, 2}, "SCALAR");
  const size_t moves = b.addFloats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
  b.doc["animations"] = Json::array();
  for (int a = 0; a < animations; ++a) {
    b.doc["animations"].push_back(
        {{"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})},
         {"samplers", Json::array({{{"input", times}, {"output", moves}}})}});
  }
  return b;
}

TEST(GltfLimits, AnimationsAreCapped) {
  GltfLoadOptions options;
  options.limits.maxAnimations = 2;
  expectRefused(load(animatedTriangle(3), options), {"animations: 3 animations is over the limit of 2"});
  ASSERT_TRUE(load(animatedTriangle(2), options));
}

TEST(GltfLimits, AnimationKeysAreCappedOverAllChannels) {
  GltfLoadOptions options;
  options.limits.maxAnimationKeys = 8;  // three animations of 3 keys each, sharing one accessor
  expectRefused(load(animatedTriangle(3), options), {"animations[2].samplers[0].input", "more than 8 keys in all, the limit"});
  options.limits.maxAnimationKeys = 9;
  ASSERT_TRUE(load(animatedTriangle(3), options));
}

TEST(GltfLimits, NamesAreCapped) {
  GltfLoadOptions options;
  options.limits.maxNameBytes = 8;
  Builder node = triangleDocument();
  node.doc["nodes"][0]["name"] = "nine char";
  expectRefused(load(node, options), {"nodes[0].name: 9 bytes is over the limit of 8 bytes for names"});
  Builder animation = animatedTriangle(1);
  animation.doc["nodes"][0]["name"] = "short";
  animation.doc["animations"][0]["name"] = "a long walk";
  expectRefused(load(animation, options), {"animations[0].name: 11 bytes is over the limit of 8"});
  Builder material = triangleDocument();
  material.doc["nodes"][0]["name"] = "short";
  material.doc["materials"] = Json::array({{{"name", "shiny paint"}}});
  expectRefused(load(material, options), {"materials[0].name: 11 bytes is over the limit of 8"});
}

TEST(GltfLimits, SkinJointsAreCappedAtTheBoneLimit) {
  Builder b = triangleDocument();
  b.doc["skins"] = Json::array({{{"joints", std::vector<int>(1025, 0)}}});
  expectRefused(load(b), {"skins[0].joints: 1025 joints is over the limit of 1024"});
}

TEST(GltfLimits, JsonNestingIsCapped) {
  Builder b = triangleDocument();
  Json deep = Json::array();
  for (int i = 0; i < 70; ++i) deep = Json::array({deep});
  b.doc["extras"] = deep;
  expectRefused(load(b), {"the JSON nests deeper than 64 levels, the limit"});
}

// tinygltf converts "extras" recursively; a very deep document must be
// refused by the pre-scan, not crash on stack depth.
TEST(GltfLimits, VeryDeepJsonDoesNotCrash) {
  const fs::path path = freshDir() / "doc.gltf";
  writeText(path, R"({"asset": {"version": "2.0"}, "extras": )" + std::string(200000, '[') + std::string(200000, ']') + "}");
  Result<scene::SkinnedModel> m = loadGltfModel(path);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "nests deeper than 64 levels");
}

TEST(GltfLimits, JsonValuesAreCapped) {
  Builder b = triangleDocument();
  b.doc["extras"] = std::vector<int>(1000, 7);
  GltfLoadOptions options;
  options.limits.maxJsonValues = 999;
  expectRefused(load(b, options), {"the JSON holds more than 999 values, the limit"});
}

TEST(GltfLimits, ModelFileSizeIsCapped) {
  const Builder b = triangleDocument();
  const fs::path path = writeDoc(b);
  GltfLoadOptions options;
  options.limits.maxFileBytes = fs::file_size(path) - 1;
  expectRefused(loadGltfModel(path, options), {"over the limit of " + std::to_string(options.limits.maxFileBytes) + " bytes for model files"});
  const std::vector<std::byte> bytes = asBytes(gltfText(b.doc, b.bin));
  options.limits.maxFileBytes = bytes.size() - 1;
  Result<scene::SkinnedModel> m = model::parseGltfModel(bytes, path.parent_path(), "doc.gltf", options);
  expectRefused(m, {"for model files"});
}

// A buffer view image past its buffer: tinygltf 2.7.0 would hand the decoder
// bytes beyond the buffer; the pre-scan refuses it.
TEST(GltfLimits, ImageBufferViewOutsideItsBufferIsRefused) {
  Builder b = triangleDocument();
  b.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 20}, {"byteLength", 1000}});
  b.doc["images"] = Json::array({{{"bufferView", 1}, {"mimeType", "image/png"}}});
  expectRefused(load(b), {"images[0].bufferView: bufferViews[1] spans bytes 20..1020, outside buffers[0] (36 bytes)"});
}

// The triangle document as doc.glb in a fresh folder, which loads: the
// tests below break it one way each.
fs::path goodGlb(const Builder& b, std::vector<uint8_t>& glb) {
  const fs::path path = freshDir() / "doc.glb";
  glb = glbBytes(b.doc, b.bin);
  writeBytes(path, glb);
  EXPECT_TRUE(loadGltfModel(path));
  return path;
}

// A BIN chunk that runs past the header's total length (a fuzzer's find: a
// file rewritten for a compressed mesh ends at that length, and tinygltf
// 2.7.0 read the chunk as long as it claimed) is refused, whatever follows.
TEST(GltfLimits, GlbBinChunkPastTheStatedLengthIsRefused) {
  std::vector<uint8_t> glb;
  const fs::path path = goodGlb(triangleDocument(), glb);
  const uint32_t length = static_cast<uint32_t>(glb.size()) - 4;  // the file itself stays whole
  std::memcpy(glb.data() + 8, &length, 4);
  writeBytes(path, glb);
  Result<scene::SkinnedModel> m = loadGltfModel(path);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.glb: not a valid .glb file (its BIN chunk of ");
  EXPECT_CONTAINS(m.error(), "runs past the stated length of " + std::to_string(length) + " bytes)");
}

// tinygltf 2.7.0 indexes .at(0) of a .glb buffer of byteLength 0 (a throw).
TEST(GltfLimits, GlbBufferOfZeroBytesIsRefused) {
  const Builder b = triangleDocument();
  std::vector<uint8_t> glb;
  const fs::path path = goodGlb(b, glb);
  Json doc = b.doc;
  doc["buffers"].push_back({{"byteLength", 0}});
  writeBytes(path, glbBytes(doc, b.bin));
  Result<scene::SkinnedModel> m = loadGltfModel(path);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.glb: buffers[1].byteLength: is 0");
}

// Two 4x4 PNGs (64 decoded bytes each) on a triangle.
Builder texturedTriangle(const fs::path& dir) {
  image::Rgba8Image png(4, 4);
  png.pixels.assign(64, 200);
  EXPECT_TRUE(image::writePng(dir / "a.png", png, {}));
  EXPECT_TRUE(image::writePng(dir / "b.png", png, {}));
  Builder b = triangleDocument();
  b.doc["images"] = Json::array({{{"uri", "a.png"}}, {{"uri", "b.png"}}});
  b.doc["textures"] = Json::array({{{"source", 0}}, {{"source", 1}}});
  b.doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                                    {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 1;
  return b;
}

TEST(GltfLimits, ImageTexelsAreCappedWithANote) {
  const fs::path dir = freshDir();
  const Builder b = texturedTriangle(dir);
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  GltfLoadOptions options;
  options.limits.maxTextureTexels = 15;
  Result<scene::SkinnedModel> m = loadGltfModel(dir / "doc.gltf", options);
  ASSERT_TRUE(m) << m.error();
  EXPECT_TRUE(m->materials.textures.empty());
  EXPECT_CONTAINS(allNotes(*m), "images[0] is 4x4, over the limit of 15 texels; it is not loaded");
}

TEST(GltfLimits, DecodedImageBytesAreCappedOverAllImages) {
  const fs::path dir = freshDir();
  const Builder b = texturedTriangle(dir);
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  GltfLoadOptions options;
  options.limits.maxImageBytes = 100;
  Result<scene::SkinnedModel> m = loadGltfModel(dir / "doc.gltf", options);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->materials.textures.size(), 1u) << "the first image fits, the second does not";
  EXPECT_CONTAINS(allNotes(*m), "images[1] (4x4) would take the decoded images past 100 bytes, the limit");
  options.limits.maxImageBytes = 128;
  Result<scene::SkinnedModel> both = loadGltfModel(dir / "doc.gltf", options);
  ASSERT_TRUE(both) << both.error();
  EXPECT_EQ(both->materials.textures.size(), 2u);
}

// Images decoded on a pool (options.pool) make the same model as on one
// thread: the same texels, and the notes of the images that fail (one that
// does not decode, one over the texel limit) in image order.
TEST(GltfLimits, ImagesDecodedOnAPoolAreTheSameAndTheirNotesInOrder) {
  const fs::path dir = freshDir();
  for (const char* name : {"a.png", "c.png", "d.png"}) {
    const uint32_t side = std::string(name) == "d.png" ? 5 : 4;
    image::Rgba8Image png(side, side);
    for (size_t i = 0; i < png.pixels.size(); ++i) png.pixels[i] = static_cast<uint8_t>(i * 7 + static_cast<unsigned char>(name[0]));
    ASSERT_TRUE(image::writePng(dir / name, png, {}));
  }
  writeText(dir / "b.png", "not a PNG at all");
  Builder b = triangleDocument();
  b.doc["images"] = Json::array({{{"uri", "a.png"}}, {{"uri", "b.png"}}, {{"uri", "c.png"}}, {{"uri", "d.png"}}});
  b.doc["textures"] = Json::array();
  b.doc["materials"] = Json::array();
  for (int i = 0; i < 4; ++i) {
    b.doc["textures"].push_back({{"source", i}});
    b.doc["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", i}}}}}});
  }
  writeText(dir / "doc.gltf", gltfText(b.doc, b.bin));
  GltfLoadOptions options;
  options.limits.maxTextureTexels = 20;  // d.png's 25 are over
  Result<scene::SkinnedModel> alone = loadGltfModel(dir / "doc.gltf", options);
  ASSERT_TRUE(alone) << alone.error();
  WorkerPool pool(4);
  options.pool = &pool;
  Result<scene::SkinnedModel> pooled = loadGltfModel(dir / "doc.gltf", options);
  ASSERT_TRUE(pooled) << pooled.error();
  ASSERT_EQ(alone->materials.textures.size(), 2u) << "a.png and c.png";
  ASSERT_EQ(pooled->materials.textures.size(), 2u);
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(pooled->materials.textures[t].name, alone->materials.textures[t].name);
    EXPECT_EQ(pooled->materials.textures[t].rgba, alone->materials.textures[t].rgba);
  }
  EXPECT_NE(alone->materials.textures[0].rgba, alone->materials.textures[1].rgba);
  EXPECT_EQ(allNotes(*pooled), allNotes(*alone));
  const std::string notes = allNotes(*pooled);
  const size_t undecoded = notes.find("images[1] could not be decoded");
  const size_t over = notes.find("images[3] is 5x5, over the limit of 20 texels");
  ASSERT_NE(undecoded, std::string::npos) << notes;
  ASSERT_NE(over, std::string::npos) << notes;
  EXPECT_LT(undecoded, over) << "in image order, though the limit is found before the decode";
}

// The documented defaults (docs/limits.md).
TEST(GltfLimits, DefaultsAreTheDocumentedOnes) {
  const model::GltfLimits l;
  EXPECT_EQ(l.maxFileBytes, 1ull << 30);
  EXPECT_EQ(l.maxExternalFileBytes, 1ull << 30);
  EXPECT_EQ(l.maxDataUriBytes, 256ull << 20);
  EXPECT_EQ(l.maxResourceBytes, 2ull << 30);
  EXPECT_EQ(l.maxJsonDepth, 64u);
  EXPECT_EQ(l.maxJsonValues, 1ull << 24);
  EXPECT_EQ(l.maxAccessorElements, 1ull << 24);
  EXPECT_EQ(l.maxAccessorComponents, 1ull << 26);
  EXPECT_EQ(l.maxDecodedComponents, 1ull << 30);
  EXPECT_EQ(l.maxVertices, 1ull << 24);
  EXPECT_EQ(l.maxIndices, 1ull << 26);
  EXPECT_EQ(l.maxAnimations, 4096u);
  EXPECT_EQ(l.maxAnimationKeys, 1ull << 24);
  EXPECT_EQ(l.maxNameBytes, 1024u);
  EXPECT_EQ(l.maxTextureTexels, 1u << 26);
  EXPECT_EQ(l.maxImageBytes, 1ull << 30);
}

}  // namespace
}  // namespace skinview::testing::gltf
