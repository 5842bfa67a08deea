// parseGltfModel, the in-memory entry point: the same model as loadGltfModel
// from .gltf text and from .glb bytes, messages prefixed with the given name,
// and no crash or hang on cut, changed or empty bytes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "tests/model/gltf_test_support.hpp"
#include "tests/model/model_compare.hpp"

namespace skinview::testing::gltf {
namespace {

namespace fs = std::filesystem;
using model::parseGltfModel;

// The triangle with an animated node, embedded buffer.
Builder animatedTriangle() {
  Builder b = triangleDocument();
  const size_t times = b.addFloats({0, 1}, "SCALAR");
  const size_t moves = b.addFloats({0, 0, 0, 1, 0, 0}, "VEC3");
  b.doc["animations"] = Json::array(
      {{{"name", "slide"},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})},
        {"samplers", Json::array({{{"input", times}, {"output", moves}}})}}});
  return b;
}

TEST(GltfInMemory, TextAndGlbGiveWhatTheFileLoaderGives) {
  const Builder b = animatedTriangle();
  const fs::path dir = freshDir();
  const std::string text = gltfText(b.doc, b.bin);
  const std::vector<uint8_t> glb = glbBytes(b.doc, b.bin);
  writeText(dir / "doc.gltf", text);
  writeBytes(dir / "doc.glb", glb);
  Result<scene::SkinnedModel> fromFile = model::loadGltfModel(dir / "doc.gltf");
  ASSERT_TRUE(fromFile) << fromFile.error();
  Result<scene::SkinnedModel> fromText = parseGltfModel(asBytes(text), dir, "doc.gltf");
  ASSERT_TRUE(fromText) << fromText.error();
  Result<scene::SkinnedModel> fromGlb = parseGltfModel(asBytes(glb), dir, "doc.glb");
  ASSERT_TRUE(fromGlb) << fromGlb.error();
  EXPECT_EQ(fromText->name, "doc");
  EXPECT_EQ(fromText->mesh.vertices.size(), 3u);
  ASSERT_EQ(fromText->animations.size(), 1u);
  EXPECT_EQ(fromText->animations[0].name, "slide");
  EXPECT_TRUE(compareModels(*fromFile, *fromText).empty()) << compareModels(*fromFile, *fromText);
  EXPECT_TRUE(compareModels(*fromFile, *fromGlb).empty()) << compareModels(*fromFile, *fromGlb);
}

TEST(GltfInMemory, ErrorsArePrefixedWithTheName) {
  Builder b = triangleDocument();
  b.doc["nodes"][0]["mesh"] = 4;
  Result<scene::SkinnedModel> m = parseGltfModel(asBytes(gltfText(b.doc, b.bin)), freshDir(), "fuzz input 7");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().rfind("fuzz input 7: nodes[0]", 0), 0u) << m.error();
}

TEST(GltfInMemory, EmptyAndTinyInputsFail) {
  const fs::path dir = freshDir();
  for (const std::string& text : {std::string(), std::string("{"), std::string("glTF"), std::string("glTF\2\0\0\0", 8),
                                 std::string("{}"), std::string("null"), std::string("\xef\xbb\xbf")}) {
    SCOPED_TRACE(::testing::PrintToString(text));
    Result<scene::SkinnedModel> m = parseGltfModel(asBytes(text), dir, "tiny.gltf");
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().rfind("tiny.gltf: ", 0), 0u) << m.error();
  }
}

// Every cut and a spread of single-byte changes of a .gltf and a .glb: each
// either loads or fails with the name first, and the whole run is quick.
TEST(GltfInMemory, CutAndChangedBytesNeverCrashOrHang) {
  const Builder b = animatedTriangle();
  const fs::path dir = freshDir();
  const std::vector<std::byte> text = asBytes(gltfText(b.doc, b.bin));
  const std::vector<std::byte> glb = asBytes(glbBytes(b.doc, b.bin));
  const auto start = std::chrono::steady_clock::now();
  size_t runs = 0;
  for (const std::vector<std::byte>* input : {&text, &glb}) {
    const size_t step = std::max<size_t>(1, input->size() / 300);
    for (size_t cut = 0; cut < input->size(); cut += step) {
      Result<scene::SkinnedModel> m = parseGltfModel(std::span(input->data(), cut), dir, "cut");
      if (!m) {
        EXPECT_EQ(m.error().rfind("cut: ", 0), 0u) << m.error();
      }
      ++runs;
    }
    for (size_t at = 0; at < input->size(); at += step) {
      for (const std::byte value : {std::byte{0}, std::byte{0xff}, std::byte{'9'}, std::byte{'"'}, std::byte{'['}}) {
        std::vector<std::byte> changed = *input;
        changed[at] = value;
        Result<scene::SkinnedModel> m = parseGltfModel(changed, dir, "changed");
        if (!m) {
          EXPECT_EQ(m.error().rfind("changed: ", 0), 0u) << m.error();
        }
        ++runs;
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(runs, 1000u);
  EXPECT_LT(seconds, 60.0);
}

}  // namespace
}  // namespace skinview::testing::gltf
