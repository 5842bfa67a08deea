// The DirectX .x importer (engine/model/x_loader.hpp) on files the tests
// write, with positions derived by hand in D3D's terms and then mirrored
// (docs/x-import.md: z -> -z, winding reversed), and on the real exporters'
// files of Debian's assimp-testmodels: the three encodings of one cube give
// identical models, a file the tests compress themselves (many blocks, block
// boundaries inside tokens) reads like its source, the rotation keys agree
// with the frame matrices, and Assimp's counts agree with ours.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "engine/model/x_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"

using namespace skinview;

namespace {

const std::filesystem::path kAssimpX = "/usr/share/assimp/models/X";

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

scene::SkinnedRuntime runtimeOf(const std::string& text, const std::string& name = "hand.x") {
  Result<scene::SkinnedModel> m = model::parseXModel(text, name, {});
  EXPECT_TRUE(m) << (m ? "" : m.error());
  if (!m) return {};
  Result<scene::SkinnedRuntime> r = scene::buildSkinnedRuntime(*m);
  EXPECT_TRUE(r) << (r ? "" : r.error());
  return r ? std::move(r).value() : scene::SkinnedRuntime{};
}

void expectNear(const glm::vec3& got, const glm::vec3& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-5f) << what;
  EXPECT_NEAR(got.y, want.y, 1e-5f) << what;
  EXPECT_NEAR(got.z, want.z, 1e-5f) << what;
}

// Two nested frames and a rigid mesh away from its frame's origin.
//   Root: translation (10, 0, 0). Arm: rows (0,1,0), (-1,0,0), (0,0,1): x -> y,
//   y -> -x (v' = v M), then translation (0, 2, 0).
//   (1,0,5) -> (0,1,5) + (0,2,0) + (10,0,0) = (10,3,5), engine (10,3,-5);
//   (2,0,5) -> (10,4,5) -> (10,4,-5); (1,1,5) -> (-1,1,5) -> (9,3,5) -> (9,3,-5).
const char* kFrames = R"(xof 0303txt 0032
template Frame { <3D82AB46-62DA-11cf-AB39-0020AF71E433> [...] }
Frame Root {
  FrameTransformMatrix { 1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1;; }
  Frame Arm {
    FrameTransformMatrix { 0,1,0,0, -1,0,0,0, 0,0,1,0, 0,2,0,1;; }
    Mesh ArmMesh {
      3; 1;0;5;, 2;0;5;, 1;1;5;;
      1; 3;0,1,2;;
    }
  }
}
)";

TEST(XImport, FramesAndARigidMeshAwayFromItsFrameOrigin) {
  const scene::SkinnedRuntime rt = runtimeOf(kFrames);
  ASSERT_EQ(rt.skeleton.boneCount(), 2u);
  EXPECT_EQ(rt.skeleton.names[1], "Arm");
  EXPECT_EQ(rt.skeleton.parents[1], 0);
  Result<scene::PosedMesh> bind = scene::poseReference(rt, std::nullopt, 0.0f);
  ASSERT_TRUE(bind) << bind.error();
  ASSERT_EQ(bind->positions.size(), 3u);
  expectNear(bind->positions[0], {10, 3, -5}, "vertex 0");
  expectNear(bind->positions[1], {10, 4, -5}, "vertex 1");
  expectNear(bind->positions[2], {9, 3, -5}, "vertex 2");
  // D3D's clockwise (0, 1, 2) is counter-clockwise once mirrored: reversed.
  EXPECT_EQ(rt.indices, (std::vector<uint32_t>{0, 2, 1}));
}

// A mirrored frame (x scaled by -1): the mirror between D3D and the engine is
// applied on both sides of every matrix, so the frame's determinant stays -1
// and its vertex (1, 2, 3) goes to D3D's (-1, 2, 3), mirrored (-1, 2, -3).
TEST(XImport, AMirroredRigKeepsItsDeterminant) {
  const scene::SkinnedRuntime rt = runtimeOf(R"(xof 0303txt 0032
Frame Mirror {
  FrameTransformMatrix { -1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1;; }
  Mesh M { 3; 1;2;3;, 2;2;3;, 1;3;3;; 1; 3;0,1,2;; }
}
)");
  ASSERT_EQ(rt.skeleton.boneCount(), 1u);
  EXPECT_LT(glm::determinant(rt.skeleton.bindPose[0].matrix()), 0.0f);
  Result<scene::PosedMesh> bind = scene::poseReference(rt, std::nullopt, 0.0f);
  ASSERT_TRUE(bind) << bind.error();
  expectNear(bind->positions[0], {-1, 2, -3}, "mirrored vertex");
}

// A skinned triangle and two animation sets. The vertex (1,1,2) is (1,0,2) in
// the bone's space (offset: translation (0,-1,0)). The rotation keys are
// stored w first, as the conjugate of the rotation D3DX makes the matrix
// from: (w, z) = (0.7071, 0.7071) is -90 degrees about z, which takes
// (1,0,2) to (0,-1,2). "Turn" starts there (tick 0) and ends at identity
// (tick 100, at 100 ticks per second): the bind pose (the frame matrix) is
// not its first key. "Lift" is one matrix key: translation (0,3,0).
const char* kSkin = R"(xof 0303txt 0032
AnimTicksPerSecond { 100; }
Frame Root {
  FrameTransformMatrix { 1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1;; }
  Frame Bone {
    FrameTransformMatrix { 1,0,0,0, 0,1,0,0, 0,0,1,0, 0,1,0,1;; }
  }
  Mesh Skin {
    3; 1;1;2;, 2;1;2;, 1;2;2;;
    1; 3;0,1,2;;
    MeshNormals { 1; 0;0;-1;; 1; 3;0,0,0;; }
    SkinWeights { "Bone"; 3; 0,1,2; 1.0,1.0,1.0; 1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-1,0,1;; }
  }
}
AnimationSet Turn {
  Animation { {Bone}
    AnimationKey { 0; 2; 0;4;0.70710678,0,0,0.70710678;;, 100;4;1,0,0,0;;; }
    AnimationKey { 2; 1; 0;3;0,1,0;;; }
  }
}
AnimationSet Lift {
  Animation { { Bone }
    AnimationKey { 4; 1; 0;16;1,0,0,0, 0,1,0,0, 0,0,1,0, 0,3,0,1;;; }
  }
}
AnimationSet Grow {
  Animation { {Bone}
    AnimationKey { 1; 1; 0;3;2,2,2;;; }
    AnimationOptions { 1; 0; }
  }
}
)";

TEST(XImport, SkinWeightsRotationKeysWFirstAndAMatrixKey) {
  const scene::SkinnedRuntime rt = runtimeOf(kSkin);
  ASSERT_EQ(rt.animations.size(), 3u);
  EXPECT_EQ(rt.animations[0].name, "Turn");
  EXPECT_FLOAT_EQ(rt.animations[0].duration, 1.0f);
  auto at = [&](std::optional<size_t> anim, float t) {
    Result<scene::PosedMesh> p = scene::poseReference(rt, anim, t);
    EXPECT_TRUE(p) << p.error();
    return p ? p->positions[0] : glm::vec3(NAN);
  };
  expectNear(at(std::nullopt, 0.0f), {1, 1, -2}, "bind pose (the frame matrices)");
  expectNear(at(size_t{0}, 0.0f), {0, 0, -2}, "Turn at its first key: -90 degrees about z");
  expectNear(at(size_t{0}, 0.5f), {0.70710678f, 1.0f - 0.70710678f, -2}, "Turn halfway: -45 degrees");
  expectNear(at(size_t{0}, 1.0f), {1, 1, -2}, "Turn at its last key: identity");
  expectNear(at(size_t{1}, 0.0f), {1, 3, -2}, "Lift: the matrix key");
  // Grow: a scale key (2,2,2): (1,0,2) * 2 + (0,1,0) = (2,1,4), mirrored (2,1,-4).
  expectNear(at(size_t{2}, 0.0f), {2, 1, -4}, "Grow: the scale key");
  // The normal (0,0,-1) mirrored.
  expectNear(rt.normals[0], {0, 0, 1}, "normal");
}

// n-gons as fans, MeshNormals with their own face list (one position with
// two normals is two vertices), texture coordinates, vertex colours, and a
// material list of two materials.
const char* kQuads = R"(xof 0303txt 0032
Mesh Quads {
  6; 0;0;0;, 1;0;0;, 1;1;0;, 0;1;0;, 2;0;0;, 2;1;0;;
  2; 4;0,1,2,3;, 4;1,4,5,2;;
  MeshNormals { 2; 0;0;-1;, 0;1;0;; 2; 4;0,0,0,0;, 4;1,1,1,1;; }
  MeshTextureCoords { 6; 0;0;, 1;0;, 1;1;, 0;1;, 0.5;0.5;, 0.25;0.75;; }
  MeshVertexColors { 1; 4; 1;0;0;1;;; }
  MeshMaterialList { 2; 2; 1,0;;
    Material Red { 1;0;0;1;; 10; 0;0;0;; 0;0;0;; }
    Material Blue { 0;0;1;0.5;; 10; 0;0;0;; 0;0;0;; }
  }
}
)";

TEST(XImport, NgonsNormalsOfTheirOwnTexcoordsColoursAndMaterials) {
  Result<scene::SkinnedModel> m = model::parseXModel(kQuads, "quads.x", {});
  ASSERT_TRUE(m) << m.error();
  const scene::SkinnedMesh& mesh = m->mesh;
  EXPECT_EQ(mesh.indices.size(), 12u);  // two quads, two triangles each
  // Positions 1 and 2 are corners of both quads, with different normals: split.
  EXPECT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(m->materials.materials.size(), 2u);
  EXPECT_EQ(m->materials.materials[1].baseColorFactor, glm::vec4(0, 0, 1, 0.5f));
  // Faces grouped by material: face 1 (Red, material 0) first.
  ASSERT_EQ(mesh.submeshes.size(), 2u);
  EXPECT_EQ(mesh.submeshes[0].material, 0u);
  EXPECT_EQ(mesh.submeshes[0].indexCount, 6u);
  bool sawColour = false, sawUv = false;
  for (const scene::SkinnedVertex& v : mesh.vertices) {
    if (v.position == glm::vec3(2, 0, 0)) {
      sawColour = v.color == glm::vec4(1, 0, 0, 1);
      sawUv = v.texcoord == glm::vec2(0.5f, 0.5f);
      EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    }
  }
  EXPECT_TRUE(sawColour);
  EXPECT_TRUE(sawUv);
}

// --- Real files ------------------------------------------------------------

scene::SkinnedModel loadReal(const std::string& name) {
  Result<scene::SkinnedModel> m = model::loadXModel(kAssimpX / name);
  EXPECT_TRUE(m) << name << ": " << (m ? "" : m.error()) << " (Debian package assimp-testmodels)";
  return m ? std::move(m).value() : scene::SkinnedModel{};
}

bool sameModel(const scene::SkinnedModel& a, const scene::SkinnedModel& b) {
  if (a.mesh.vertices.size() != b.mesh.vertices.size() || a.mesh.indices != b.mesh.indices) return false;
  for (size_t v = 0; v < a.mesh.vertices.size(); ++v) {
    const auto& x = a.mesh.vertices[v];
    const auto& y = b.mesh.vertices[v];
    if (x.position != y.position || x.normal != y.normal || x.texcoord != y.texcoord ||
        !std::ranges::equal(a.mesh.jointsOf(v), b.mesh.jointsOf(v)) ||
        !std::ranges::equal(a.mesh.weightsOf(v), b.mesh.weightsOf(v))) {
      return false;
    }
  }
  if (a.skeleton.bones.size() != b.skeleton.bones.size()) return false;
  for (size_t i = 0; i < a.skeleton.bones.size(); ++i) {
    if (a.skeleton.bones[i].name != b.skeleton.bones[i].name || a.skeleton.bones[i].bind.matrix() != b.skeleton.bones[i].bind.matrix()) {
      return false;
    }
  }
  return a.palette.size() == b.palette.size();
}

TEST(XImportReal, MalformedFilesFailCleanlyAndTheFormIsToldByContent) {
  // OV_GetNextToken: the compressed cube with one byte of its deflate data
  // corrupted, which inflates without a zlib error to 3 bytes short.
  Result<scene::SkinnedModel> corrupt = model::parseXModel(readFile(kAssimpX / "OV_GetNextToken"), "OV_GetNextToken", {});
  ASSERT_FALSE(corrupt);
  EXPECT_NE(corrupt.error().find("OV_GetNextToken: byte "), std::string::npos) << corrupt.error();
  Result<scene::SkinnedModel> empty = model::loadXModel(kAssimpX / "../invalid/empty.x");
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().find("empty.x: not a DirectX .x file"), std::string::npos) << empty.error();
  // TestFormatDetection: test.x without its extension.
  EXPECT_TRUE(model::parseXModel(readFile(kAssimpX / "TestFormatDetection"), "TestFormatDetection", kAssimpX));
}

// The binary cube rewritten with 64-bit floats ("0064"): every float list's
// values widened to doubles, every other token copied.
std::string widenFloats(const std::string& file) {
  std::string out = file.substr(0, 12) + "0064";
  size_t p = 16;
  auto u16 = [&](size_t at) {
    uint16_t v = 0;
    std::memcpy(&v, file.data() + at, 2);
    return v;
  };
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, file.data() + at, 4);
    return v;
  };
  while (p + 2 <= file.size()) {
    const uint16_t id = u16(p);
    size_t length = 2;
    if (id == 1 || id == 2) length = 6 + u32(p + 2);
    if (id == 3) length = 6;
    if (id == 5) length = 18;
    if (id == 6) length = 6 + 4 * size_t{u32(p + 2)};
    if (id == 7) {
      const uint32_t n = u32(p + 2);
      out.append(file, p, 6);
      for (uint32_t k = 0; k < n; ++k) {
        float f = 0.0f;
        std::memcpy(&f, file.data() + p + 6 + 4 * k, 4);
        const double d = f;
        out.append(reinterpret_cast<const char*>(&d), 8);
      }
      p += 6 + 4 * size_t{n};
      continue;
    }
    out.append(file, p, length);
    p += length;
  }
  return out;
}

TEST(XImportReal, SixtyFourBitFloatsReadLikeThirtyTwo) {
  const std::string narrow = readFile(kAssimpX / "test_cube_binary.x");
  const std::string wide = widenFloats(narrow);
  EXPECT_EQ(wide.substr(12, 4), "0064");
  EXPECT_GT(wide.size(), narrow.size());
  Result<scene::SkinnedModel> a = model::parseXModel(narrow, "cube32.x", {});
  Result<scene::SkinnedModel> b = model::parseXModel(wide, "cube64.x", {});
  ASSERT_TRUE(a && b) << (a ? "" : a.error()) << (b ? "" : b.error());
  EXPECT_TRUE(sameModel(*a, *b));
}

TEST(XImportReal, TheThreeEncodingsOfTheCubeAreOneModel) {
  const scene::SkinnedModel text = loadReal("test_cube_text.x");
  const scene::SkinnedModel binary = loadReal("test_cube_binary.x");
  const scene::SkinnedModel compressed = loadReal("test_cube_compressed.x");
  EXPECT_EQ(text.mesh.vertices.size(), 24u);
  EXPECT_TRUE(sameModel(text, binary));
  EXPECT_TRUE(sameModel(binary, compressed));
}

// MSZIP as D3DX writes it: raw deflate blocks of at most `block` bytes, each
// with the previous 32 KiB of output as its dictionary, "CK" before each.
std::string compressMszip(const std::string& file, size_t block, const char* format) {
  std::string out = file.substr(0, 8) + format + file.substr(12, 4);
  const std::string content = file.substr(16);
  const uint32_t total = static_cast<uint32_t>(content.size() + 16);
  out.append(reinterpret_cast<const char*>(&total), 4);
  for (size_t at = 0; at < content.size(); at += block) {
    const size_t n = std::min(block, content.size() - at);
    z_stream z{};
    EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY), Z_OK);
    const size_t dict = std::min<size_t>(at, 32768);
    if (dict) deflateSetDictionary(&z, reinterpret_cast<const Bytef*>(content.data() + at - dict), static_cast<uInt>(dict));
    std::string packed(deflateBound(&z, static_cast<uLong>(n)) + 16, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(content.data() + at));
    z.avail_in = static_cast<uInt>(n);
    z.next_out = reinterpret_cast<Bytef*>(packed.data());
    z.avail_out = static_cast<uInt>(packed.size());
    EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    packed.resize(packed.size() - z.avail_out);
    deflateEnd(&z);
    const uint16_t usize = static_cast<uint16_t>(n), csize = static_cast<uint16_t>(packed.size() + 2);
    out.append(reinterpret_cast<const char*>(&usize), 2);
    out.append(reinterpret_cast<const char*>(&csize), 2);
    out += "CK" + packed;
  }
  return out;
}

TEST(XImportReal, FilesWeCompressOurselvesReadLikeTheirSource) {
  for (const char* name : {"test_cube_binary.x", "test_cube_text.x", "Testwuson.X"}) {
    const std::string source = readFile(kAssimpX / name);
    ASSERT_FALSE(source.empty()) << name;
    const bool binary = source.substr(8, 4) == "bin ";
    // 37-byte blocks: boundaries fall inside tokens and numbers.
    const std::string packed = compressMszip(source, 37, binary ? "bzip" : "tzip");
    Result<scene::SkinnedModel> a = model::parseXModel(source, name, {});
    Result<scene::SkinnedModel> b = model::parseXModel(packed, name, {});
    ASSERT_TRUE(a && b) << name << ": " << (a ? "" : a.error()) << (b ? "" : b.error());
    EXPECT_TRUE(sameModel(*a, *b)) << name;
    // A block cut short, and a size claim past the cap (a zip bomb), are refused.
    EXPECT_FALSE(model::parseXModel(packed.substr(0, packed.size() - 5), name, {}));
    model::XLoadOptions small;
    small.limits.maxDecompressedBytes = 1000;
    Result<scene::SkinnedModel> bomb = model::parseXModel(packed, name, {}, small);
    EXPECT_FALSE(bomb);
    if (!bomb) {
      EXPECT_NE(bomb.error().find("the limit is 1000 bytes"), std::string::npos) << bomb.error();
    }
  }
}

TEST(XImportReal, RotationKeysAgreeWithTheFrameMatrices) {
  // Wuson_Bind holds the bind pose as keys: every keyed frame must come out
  // as its FrameTransformMatrix says, which pins the w-first conjugate
  // convention and the mirror of rotations.
  const scene::SkinnedModel m = loadReal("Testwuson.X");
  ASSERT_EQ(m.animations.size(), 3u);
  const anim::RawAnimation& bindSet = m.animations[2];
  EXPECT_EQ(bindSet.name, "Wuson_Bind");
  size_t checked = 0;
  for (const anim::RawTrack& t : bindSet.tracks) {
    if (t.rotation.empty()) continue;
    for (const anim::RawBone& b : m.skeleton.bones) {
      if (b.name != t.bone) continue;
      EXPECT_GT(std::abs(glm::dot(glm::normalize(t.rotation.values[0]), b.bind.rotation)), 0.9999f) << b.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 30u);
}

// Assimp's reading of the same files (`assimp info FILE -r`, Debian's
// assimp-utils): faces, skin bones, animations, the bounding box of the
// meshes as stored agree; nodes are our bones plus Assimp's "$dummy_root"
// when a file has several root frames (docs/x-import.md).
struct AssimpCounts {
  long nodes = -1, faces = -1, bones = -1, animations = -1;
  glm::vec3 min{0}, max{0};
};

AssimpCounts assimpInfo(const std::filesystem::path& file) {
  AssimpCounts c;
  const std::string command = "assimp info '" + file.string() + "' -r 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return c;
  char line[512];
  while (fgets(line, sizeof line, pipe.get())) {
    std::sscanf(line, "Nodes: %ld", &c.nodes);
    std::sscanf(line, "Faces: %ld", &c.faces);
    std::sscanf(line, "Bones: %ld", &c.bones);
    std::sscanf(line, "Animations: %ld", &c.animations);
    std::sscanf(line, "Minimum point (%f %f %f)", &c.min.x, &c.min.y, &c.min.z);
    std::sscanf(line, "Maximum point (%f %f %f)", &c.max.x, &c.max.y, &c.max.z);
  }
  return c;
}

TEST(XImportReal, AssimpCountsAgree) {
  for (const char* name : {"test_cube_text.x", "test_cube_binary.x", "test_cube_compressed.x", "test.x",
                           "kwxport_test_cubewithvcolors.x", "fromtruespace_bin32.x", "anim_test.x", "BCN_Epileptic.X",
                           "Testwuson.X"}) {
    const scene::SkinnedModel m = loadReal(name);
    const AssimpCounts a = assimpInfo(kAssimpX / name);
    ASSERT_GE(a.nodes, 0) << name << ": `assimp info` gave no counts (Debian package assimp-utils)";
    size_t roots = 0, dropped = 0, rigid = 0;
    for (const anim::RawBone& b : m.skeleton.bones) roots += b.parent < 0 ? 1u : 0u;
    for (const std::string& n : m.importNotes) dropped += n.find("which the file does not have") != std::string::npos ? 1u : 0u;
    for (const scene::PaletteJoint& p : m.palette) rigid += p.inverseBind == glm::mat4(1.0f) ? 1u : 0u;  // rigid entries
    EXPECT_EQ(a.nodes, static_cast<long>(m.skeleton.bones.size() + (roots > 1 ? 1 : 0))) << name;
    EXPECT_EQ(a.faces, static_cast<long>(m.mesh.indices.size() / 3)) << name;
    EXPECT_EQ(a.animations, static_cast<long>(m.animations.size())) << name;
    // Assimp's bones are the SkinWeights, ours the palette less the rigid entries,
    // plus the SkinWeights naming frames that do not exist (dropped, with a note).
    EXPECT_EQ(a.bones, static_cast<long>(m.palette.size() - rigid + dropped)) << name;
    // Assimp's box is over its meshes moved by their nodes. A rigid mesh is
    // where its frame puts it: our bind pose must have that box. A skinned
    // mesh is drawn, by D3DX as by us, at model(bone) * offset * v, which in
    // the bind pose is v itself (offset = inverse bind): Assimp's box then
    // moves it by its frame, which skinning ignores. So for skinned files the
    // check is that the bind pose gives back the stored vertices (Maya's
    // anim_test.x wrote offsets up to 0.045 off its frames, docs/x-import.md).
    Result<scene::SkinnedRuntime> rt = scene::buildSkinnedRuntime(m);
    ASSERT_TRUE(rt) << name << ": " << rt.error();
    Result<scene::PosedMesh> bind = scene::poseReference(*rt, std::nullopt, 0.0f);
    ASSERT_TRUE(bind) << bind.error();
    const bool skinned = m.palette.size() > rigid;
    if (skinned) {
      // anim_test.x: its offsets differ from its frames by up to 0.045 per matrix element,
      // which moves the bind pose by up to 0.17 units on its 13-unit cylinder.
      const float tolerance = std::string(name) == "anim_test.x" ? 0.2f : 1e-4f;
      float worst = 0.0f;
      for (size_t v = 0; v < m.mesh.vertices.size(); ++v) {
        worst = std::max(worst, glm::length(bind->positions[v] - m.mesh.vertices[v].position));
      }
      EXPECT_LE(worst, tolerance) << name << ": the bind pose moves a stored vertex by " << worst;
      continue;
    }
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : bind->positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(lo[k], a.min[k], 1e-3f * std::max(1.0f, std::abs(a.min[k]))) << name << " min " << k;
      EXPECT_NEAR(hi[k], a.max[k], 1e-3f * std::max(1.0f, std::abs(a.max[k]))) << name << " max " << k;
    }
  }
}

}  // namespace
