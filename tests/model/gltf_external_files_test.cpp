// What a glTF's buffer and image URIs may reach (engine/model/gltf/gltf_uri.hpp):
// files inside the model's folder load; "..", absolute paths, percent-encoded
// escapes and symbolic links that lead out are refused with a message naming
// the file, the element and the URI, and load with allowExternalFiles; a
// missing file names the element and the path; data URIs and external files
// are capped in size. Every test lays out its own folders:
//   <test dir>/model    the .gltf (the model's folder)
//   <test dir>/outside  files the model must not reach by default
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/image/png_io.hpp"
#include "engine/model/gltf_loader.hpp"
#include "engine/model/model_loader.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

namespace fs = std::filesystem;
using model::GltfLoadOptions;
using model::loadGltfModel;

struct Layout {
  fs::path root, model, outside;
  Builder doc = triangleDocument();
  fs::path gltf() const { return model / "doc.gltf"; }
};

Layout makeLayout() {
  Layout l;
  l.root = freshDir();
  l.model = l.root / "model";
  l.outside = l.root / "outside";
  fs::create_directories(l.model);
  fs::create_directories(l.outside);
  return l;
}

// Writes the triangle's buffer to `bufferFile` and the .gltf naming it `uri`.
void writeModel(const Layout& l, const std::string& uri, const fs::path& bufferFile) {
  if (!bufferFile.empty()) {
    fs::create_directories(bufferFile.parent_path());
    writeBytes(bufferFile, l.doc.bin);
  }
  writeText(l.gltf(), gltfTextWithBufferUri(l.doc.doc, l.doc.bin, uri));
}

GltfLoadOptions allowingExternalFiles() {
  GltfLoadOptions options;
  options.allowExternalFiles = true;
  return options;
}

void expectTheTriangle(const Result<scene::SkinnedModel>& m) {
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.vertices.size(), 3u);
  EXPECT_EQ(m->mesh.vertices[2].position, glm::vec3(0, 1, 0));
}

// The message the brief gives: file, element, URI and the rule; the kind
// NotPermitted lets the caller name its way out (the CLI's
// --allow-external-files, checked in tests/app/external_files_cli_test.cpp).
void expectOutside(const Result<scene::SkinnedModel>& m, const std::string& uri, const std::string& element = "buffers[0].uri") {
  ASSERT_FALSE(m) << "a URI leading outside the model's folder loaded";
  EXPECT_CONTAINS(m.error(), "doc.gltf: " + element + " \"" + uri + "\" is outside the model's folder");
  EXPECT_EQ(m.errorKind(), ErrorKind::NotPermitted) << m.error();
}

// ---- contained references load ----

TEST(GltfExternalFiles, RelativeUrisInsideTheFolderLoad) {
  const Layout l = makeLayout();
  const std::vector<std::pair<std::string, fs::path>> cases = {
      {"buf.bin", l.model / "buf.bin"},
      {"sub/deeper/buf.bin", l.model / "sub" / "deeper" / "buf.bin"},
      {"./sub/../buf.bin", l.model / "buf.bin"},
      {"../model/buf.bin", l.model / "buf.bin"},        // climbs out and back in: inside after normalising
      {"my%20buffer.bin", l.model / "my buffer.bin"},  // percent-escapes decoded (RFC 3986)
      {"a+b.bin", l.model / "a+b.bin"},                // '+' is a '+' in a URI (tinygltf alone reads a space)
  };
  for (const auto& [uri, file] : cases) {
    SCOPED_TRACE(uri);
    writeModel(l, uri, file);
    expectTheTriangle(loadGltfModel(l.gltf()));
  }
}

TEST(GltfExternalFiles, SymbolicLinkInsideTheFolderToAFileInsideLoads) {
  const Layout l = makeLayout();
  writeModel(l, "link.bin", l.model / "real" / "buf.bin");
  fs::create_symlink(l.model / "real" / "buf.bin", l.model / "link.bin");
  expectTheTriangle(loadGltfModel(l.gltf()));
}

// ---- escapes are refused, and load with allowExternalFiles ----

TEST(GltfExternalFiles, DotDotEscapeIsRefused) {
  const Layout l = makeLayout();
  writeModel(l, "../outside/buf.bin", l.outside / "buf.bin");
  expectOutside(loadGltfModel(l.gltf()), "../outside/buf.bin");
  expectTheTriangle(loadGltfModel(l.gltf(), allowingExternalFiles()));
}

TEST(GltfExternalFiles, DeepDotDotEscapeIsRefusedWithoutTouchingTheTarget) {
  const Layout l = makeLayout();
  writeModel(l, "../../../../../../../../etc/passwd", {});
  expectOutside(loadGltfModel(l.gltf()), "../../../../../../../../etc/passwd");
}

TEST(GltfExternalFiles, AbsolutePathIsRefused) {
  const Layout l = makeLayout();
  const std::string absolute = (l.outside / "buf.bin").string();
  ASSERT_TRUE(fs::path(absolute).is_absolute());
  writeModel(l, absolute, l.outside / "buf.bin");
  Result<scene::SkinnedModel> refused = loadGltfModel(l.gltf());
  expectOutside(refused, absolute);
  EXPECT_CONTAINS(refused.error(), "absolute path");
  expectTheTriangle(loadGltfModel(l.gltf(), allowingExternalFiles()));
}

TEST(GltfExternalFiles, PercentEncodedEscapeIsDecodedThenRefused) {
  const Layout l = makeLayout();
  for (const std::string uri : {"%2e%2e/outside/buf.bin", "%2E%2E%2Foutside%2Fbuf.bin", ".%2e/outside/buf.bin"}) {
    SCOPED_TRACE(uri);
    writeModel(l, uri, l.outside / "buf.bin");
    expectOutside(loadGltfModel(l.gltf()), uri);
    expectTheTriangle(loadGltfModel(l.gltf(), allowingExternalFiles()));
  }
}

TEST(GltfExternalFiles, SymbolicLinkLeadingOutIsRefused) {
  const Layout l = makeLayout();
  writeModel(l, "link.bin", l.outside / "buf.bin");
  fs::create_symlink(l.outside / "buf.bin", l.model / "link.bin");
  Result<scene::SkinnedModel> refused = loadGltfModel(l.gltf());
  expectOutside(refused, "link.bin");
  EXPECT_CONTAINS(refused.error(), "symbolic link");
  expectTheTriangle(loadGltfModel(l.gltf(), allowingExternalFiles()));
}

TEST(GltfExternalFiles, SymbolicLinkedFolderLeadingOutIsRefused) {
  const Layout l = makeLayout();
  writeModel(l, "textures/buf.bin", l.outside / "buf.bin");
  fs::create_directory_symlink(l.outside, l.model / "textures");
  expectOutside(loadGltfModel(l.gltf()), "textures/buf.bin");
  expectTheTriangle(loadGltfModel(l.gltf(), allowingExternalFiles()));
}

TEST(GltfExternalFiles, ImageOutsideTheFolderIsRefused) {
  Layout l = makeLayout();
  image::Rgba8Image png(1, 1);
  png.pixels = {10, 20, 30, 255};
  ASSERT_TRUE(image::writePng(l.outside / "tex.png", png, {}));
  l.doc.doc["images"] = Json::array({{{"uri", "../outside/tex.png"}}});
  l.doc.doc["textures"] = Json::array({{{"source", 0}}});
  l.doc.doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  l.doc.doc["meshes"][0]["primitives"][0]["material"] = 0;
  writeModel(l, "buf.bin", l.model / "buf.bin");
  expectOutside(loadGltfModel(l.gltf()), "../outside/tex.png", "images[0].uri");
  Result<scene::SkinnedModel> allowed = loadGltfModel(l.gltf(), allowingExternalFiles());
  ASSERT_TRUE(allowed) << allowed.error();
  ASSERT_EQ(allowed->materials.textures.size(), 1u);
  EXPECT_EQ(allowed->materials.textures[0].rgba, png.pixels);
}

// The model loader (what the CLI calls) passes the option through.
TEST(GltfExternalFiles, ModelLoaderPassesTheOptionThrough) {
  const Layout l = makeLayout();
  writeModel(l, "../outside/buf.bin", l.outside / "buf.bin");
  expectOutside(model::loadModel(l.gltf()), "../outside/buf.bin");
  model::ModelLoadOptions options;
  options.allowExternalFiles = true;
  expectTheTriangle(model::loadModel(l.gltf(), options));
}

// ---- URIs that are not file references the importer reads ----

TEST(GltfExternalFiles, OtherSchemesAreRefusedEvenWithTheOption) {
  const Layout l = makeLayout();
  for (const std::string uri : {"http://example.com/buf.bin", "file:///etc/passwd", "HTTPS://example.com/x"}) {
    SCOPED_TRACE(uri);
    writeModel(l, uri, {});
    for (const GltfLoadOptions& options : {GltfLoadOptions{}, allowingExternalFiles()}) {
      Result<scene::SkinnedModel> m = loadGltfModel(l.gltf(), options);
      ASSERT_FALSE(m);
      EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri \"" + uri + "\"");
      EXPECT_CONTAINS(m.error(), "scheme");
    }
  }
}

TEST(GltfExternalFiles, BadPercentEscapesAreRefused) {
  const Layout l = makeLayout();
  for (const std::string uri : {"buf%zz.bin", "buf.bin%2", "buf%00.bin"}) {
    SCOPED_TRACE(uri);
    writeModel(l, uri, l.model / "buf.bin");
    Result<scene::SkinnedModel> m = loadGltfModel(l.gltf());
    ASSERT_FALSE(m);
    EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri \"" + uri + "\" is not a valid URI");
  }
}

// ---- missing files ----

TEST(GltfExternalFiles, MissingBufferFileNamesTheElementAndThePath) {
  const Layout l = makeLayout();
  writeModel(l, "nothere.bin", {});
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf());
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri \"nothere.bin\"");
  EXPECT_CONTAINS(m.error(), (fs::absolute(l.model) / "nothere.bin").lexically_normal().string() + " does not exist");
}

// tinygltf looks for a file it cannot find in the current folder too; a file
// there is outside the model's folder and must not be found.
TEST(GltfExternalFiles, TheCurrentFolderIsNotSearched) {
  const Layout l = makeLayout();
  writeModel(l, "buf.bin", l.root / "cwd" / "buf.bin");
  const fs::path model = fs::absolute(l.gltf());
  const fs::path previous = fs::current_path();
  fs::current_path(l.root / "cwd");
  Result<scene::SkinnedModel> m = loadGltfModel(model);
  fs::current_path(previous);
  ASSERT_FALSE(m) << "the buffer was found in the current folder";
  EXPECT_CONTAINS(m.error(), "buffers[0].uri \"buf.bin\"");
  EXPECT_CONTAINS(m.error(), "does not exist");
}

TEST(GltfExternalFiles, MissingImageIsANoteNamingThePath) {
  Layout l = makeLayout();
  l.doc.doc["images"] = Json::array({{{"uri", "nothere.png"}}});
  l.doc.doc["textures"] = Json::array({{{"source", 0}}});
  l.doc.doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  l.doc.doc["meshes"][0]["primitives"][0]["material"] = 0;
  writeModel(l, "buf.bin", l.model / "buf.bin");
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf());
  ASSERT_TRUE(m) << m.error();
  EXPECT_FALSE(m->materials.materials.at(0).baseColorTexture);
  EXPECT_CONTAINS(allNotes(*m), "images[0].uri \"nothere.png\": " +
                                    (fs::absolute(l.model) / "nothere.png").lexically_normal().string() +
                                    " does not exist");
}

// ---- sizes ----

TEST(GltfExternalFiles, DataUriOverItsCapIsRefusedNamingTheElement) {
  Builder b = triangleDocument();
  const fs::path path = freshDir() / "doc.gltf";
  const std::string text = gltfText(b.doc, b.bin);  // buffers[0] is a base64 data URI of 36 bytes
  writeText(path, text);
  GltfLoadOptions options;
  options.limits.maxDataUriBytes = 40;
  Result<scene::SkinnedModel> m = loadGltfModel(path, options);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri: a data URI of ");
  EXPECT_CONTAINS(m.error(), "over the limit of 40 bytes");
  options.limits.maxDataUriBytes = 4096;
  expectTheTriangle(loadGltfModel(path, options));
}

TEST(GltfExternalFiles, ImageDataUriOverItsCapIsRefused) {
  Builder b = triangleDocument();
  b.doc["images"] = Json::array({{{"uri", "data:image/png;base64," + std::string(200, 'A')}}});
  const fs::path path = freshDir() / "doc.gltf";
  writeText(path, gltfText(b.doc, b.bin));
  GltfLoadOptions options;
  options.limits.maxDataUriBytes = 100;
  Result<scene::SkinnedModel> m = loadGltfModel(path, options);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: images[0].uri: a data URI of 222 bytes is over the limit of 100 bytes");
}

TEST(GltfExternalFiles, UnsupportedBufferDataUriIsRefused) {
  const Layout l = makeLayout();
  writeModel(l, "data:text/csv,1,2,3", {});
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf());
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri \"data:text/csv,1,2,3\": only base64 data URIs");
}

TEST(GltfExternalFiles, BufferDataUriThatIsNotBase64NamesTheElementAndTheCharacter) {
  const Layout l = makeLayout();
  writeModel(l, "data:application/octet-stream;base64,AAAA@@not*base64", {});
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf());
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri: the data URI is not valid base64 ('@' at character 41)");
  EXPECT_EQ(m.error().find("Failed to decode"), std::string::npos) << "tinygltf's message, with the whole URI";
}

TEST(GltfExternalFiles, BufferDataUriShorterOrLongerThanByteLengthSaysBoth) {
  Builder b = triangleDocument();
  const fs::path path = freshDir() / "doc.gltf";
  Json doc = b.doc;
  const std::string uri = "data:application/octet-stream;base64," + base64Encode(b.bin);
  for (const uint64_t claimed : {uint64_t{b.bin.size()} + 4, uint64_t{b.bin.size()} - 1}) {
    doc["buffers"] = Json::array({{{"byteLength", claimed}, {"uri", uri}}});
    writeText(path, doc.dump());
    Result<scene::SkinnedModel> m = loadGltfModel(path);
    ASSERT_FALSE(m);
    EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri: the data URI holds " + std::to_string(b.bin.size()) +
                                   " bytes but byteLength is " + std::to_string(claimed));
  }
  // Unpadded base64 decodes to the same bytes: still the triangle.
  std::string unpadded = uri;
  while (unpadded.back() == '=') unpadded.pop_back();
  doc["buffers"] = Json::array({{{"byteLength", b.bin.size()}, {"uri", unpadded}}});
  writeText(path, doc.dump());
  expectTheTriangle(loadGltfModel(path));
}

TEST(GltfExternalFiles, ExternalFileOverItsCapIsRefusedBeforeItIsRead) {
  const Layout l = makeLayout();
  writeModel(l, "buf.bin", l.model / "buf.bin");  // 36 bytes
  GltfLoadOptions options;
  options.limits.maxExternalFileBytes = 35;
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf(), options);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[0].uri \"buf.bin\": ");
  EXPECT_CONTAINS(m.error(), "buf.bin is 36 bytes, over the limit of 35 bytes for external files");
  options.limits.maxExternalFileBytes = 36;
  expectTheTriangle(loadGltfModel(l.gltf(), options));
}

TEST(GltfExternalFiles, AllResourcesTogetherAreCapped) {
  Layout l = makeLayout();
  l.doc.doc["buffers"].push_back({{"uri", "second.bin"}, {"byteLength", l.doc.bin.size()}});
  writeBytes(l.model / "second.bin", l.doc.bin);
  writeModel(l, "buf.bin", l.model / "buf.bin");
  GltfLoadOptions options;
  options.limits.maxResourceBytes = 50;  // each file is 36 bytes
  Result<scene::SkinnedModel> m = loadGltfModel(l.gltf(), options);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "doc.gltf: buffers[1].uri: the model's external files and data URIs come to more than 50 bytes");
  options.limits.maxResourceBytes = 72;
  expectTheTriangle(loadGltfModel(l.gltf(), options));
}

// ---- the in-memory entry point follows the same rules, against its baseDir ----

TEST(GltfExternalFiles, ParseInMemoryResolvesAgainstTheBaseFolder) {
  const Layout l = makeLayout();
  writeBytes(l.model / "buf.bin", l.doc.bin);
  writeBytes(l.outside / "buf.bin", l.doc.bin);
  const std::vector<std::byte> inside = asBytes(gltfTextWithBufferUri(l.doc.doc, l.doc.bin, "buf.bin"));
  expectTheTriangle(model::parseGltfModel(inside, l.model, "memory.gltf"));
  const std::vector<std::byte> escape = asBytes(gltfTextWithBufferUri(l.doc.doc, l.doc.bin, "../outside/buf.bin"));
  Result<scene::SkinnedModel> refused = model::parseGltfModel(escape, l.model, "memory.gltf");
  ASSERT_FALSE(refused);
  EXPECT_CONTAINS(refused.error(), "memory.gltf: buffers[0].uri \"../outside/buf.bin\" is outside the model's folder");
  expectTheTriangle(model::parseGltfModel(escape, l.model, "memory.gltf", allowingExternalFiles()));
}

}  // namespace
}  // namespace skinview::testing::gltf
