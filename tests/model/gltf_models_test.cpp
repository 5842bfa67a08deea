// The glTF loader on the real test models in ../shared/models: counts, the
// node/skin/palette mapping, SimpleSkin skinned by hand, CesiumMan's weights
// and walk cycle, BoxAnimated's rigid node animation, and the file whose
// image is missing. Expected values come from the files themselves (read by
// the test's own accessor reader) or from hand derivations written below,
// never from the project's sampling or skinning code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::model {
namespace {

using namespace skinview::testing::gltf;  // NOLINT: test helpers

struct ModelCounts {
  const char* file;  // under ../shared/models
  size_t nodes;      // = skeleton bones
  size_t joints;     // palette entries whose bone is a skin joint
  size_t vertices;
  size_t triangles;
  size_t animations;
  size_t keys;  // sum over channels of their key counts
};

void PrintTo(const ModelCounts& c, std::ostream* os) { *os << c.file; }

// Numbers read from the JSON (python3, json module):
// - nodes: the nodes reachable from scenes[scene].nodes through children
//   (every node in each of these files).
// - joints: the length of skins[*].joints.
// - vertices: sum of accessors[POSITION].count over every primitive of every
//   mesh node; triangles: sum of accessors[indices].count / 3 (all mode 4).
// - keys: sum over animations[*].channels of accessors[sampler.input].count.
const ModelCounts kModelCounts[] = {
    // CesiumMan: 22 nodes (0..21), skins[0].joints has 19 entries; mesh 0 (node 1)
    // POSITION accessors[3].count 3273, indices accessors[0].count 14016 = 3 * 4672;
    // 1 animation of 57 channels (19 joints x T/R/S), each input with count 49: 2793.
    {"CesiumMan/CesiumMan.gltf", 22, 19, 3273, 4672, 1, 2793},
    // RiggedSimple: nodes Z_UP, Armature, Cylinder, Bone, Bone.001; skins[0].joints [3, 4];
    // POSITION accessors[3].count 160, indices accessors[0].count 564 = 3 * 188;
    // 3 channels (T/R/S of Bone.001) on input accessors[5] (count 50): 150.
    {"RiggedSimple/RiggedSimple.gltf", 5, 2, 160, 188, 1, 150},
    // SimpleSkin: 3 nodes, joints [1, 2]; POSITION accessors[1].count 10;
    // indices accessors[0].count 24 = 3 * 8; one rotation channel, input count 12.
    {"SimpleSkin/SimpleSkin.gltf", 3, 2, 10, 8, 1, 12},
    // BoxAnimated: 4 nodes, no skin; node 2 mesh 0 (POSITION accessors[2].count 96,
    // indices accessors[0].count 186 = 3 * 62) and node 3 mesh 1 (accessors[5].count 224,
    // accessors[3].count 576 = 3 * 192): 320 vertices, 254 triangles; channels:
    // node 2 rotation (input accessors[6], 2 keys), node 0 translation (accessors[8], 4 keys).
    {"BoxAnimated/BoxAnimated.gltf", 4, 0, 320, 254, 1, 6},
    // InterpolationTest: 12 root nodes (Cube, Light, Camera, Cube.001 .. Cube.009, Plane),
    // 10 mesh nodes: 9 cubes of 24 vertices / 36 indices and the plane of 4 / 6:
    // 220 vertices, 110 triangles; 9 animations of one channel, each input count 5: 45.
    {"InterpolationTest/InterpolationTest.gltf", 12, 0, 220, 110, 9, 45},
    {"InterpolationTest/InterpolationTest_missing_image.gltf", 12, 0, 220, 110, 9, 45},
};

class GltfModel : public ::testing::TestWithParam<ModelCounts> {};

TEST_P(GltfModel, LoadsWithTheCountsOfTheFile) {
  const ModelCounts& c = GetParam();
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / c.file);
  ASSERT_TRUE(model) << model.error();
  const Document doc = readDocument(kModels / c.file);
  const Json& json = doc.json;

  // Which bone names are skin joints, from skins[*].joints.
  std::set<std::string> jointNames;
  for (const Json& skin : json.value("skins", Json::array())) {
    for (const Json& j : skin["joints"]) jointNames.insert(nodeName(json, j.get<size_t>()));
  }
  size_t jointEntries = 0;
  for (uint32_t e = 0; e < model->palette.size(); ++e) jointEntries += jointNames.count(paletteBoneName(*model, e));

  EXPECT_EQ(model->skeleton.bones.size(), c.nodes);
  EXPECT_EQ(jointEntries, c.joints);
  EXPECT_EQ(model->mesh.vertices.size(), c.vertices);
  EXPECT_EQ(model->mesh.indices.size() % 3, 0u);
  EXPECT_EQ(model->mesh.indices.size() / 3, c.triangles);
  ASSERT_EQ(model->animations.size(), c.animations);
  size_t keys = 0;
  for (const anim::RawAnimation& a : model->animations) keys += totalKeys(a);
  EXPECT_EQ(keys, c.keys);
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  EXPECT_TRUE(runtime) << runtime.error();
}

TEST_P(GltfModel, BonesFollowTheNodeHierarchyAndTransforms) {
  const ModelCounts& c = GetParam();
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / c.file);
  ASSERT_TRUE(model) << model.error();
  const Json& json = readDocument(kModels / c.file).json;
  const Json& nodes = json["nodes"];
  std::vector<int> parentNode(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (const Json& child : nodes[i].value("children", Json::array()))
      parentNode[child.get<size_t>()] = static_cast<int>(i);
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string name = nodeName(json, i);
    const std::optional<uint32_t> bone = boneIndex(*model, name);
    ASSERT_TRUE(bone) << "no bone named " << name;
    const anim::RawBone& b = model->skeleton.bones[*bone];
    if (parentNode[i] < 0) {
      EXPECT_EQ(b.parent, -1) << name;
    } else {
      ASSERT_GE(b.parent, 0) << name;
      EXPECT_EQ(model->skeleton.bones[static_cast<size_t>(b.parent)].name,
                nodeName(json, static_cast<size_t>(parentNode[i])))
          << name;
    }
    // The local bind transform is the node's matrix or TRS (composed here explicitly).
    EXPECT_LT(maxDiff(transformMatrix(b.bind), nodeMatrix(nodes[i])), 1e-5) << name;
  }
}

TEST_P(GltfModel, PaletteHoldsSkinJointsWithTheirInverseBindsAndRigidMeshNodes) {
  const ModelCounts& c = GetParam();
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / c.file);
  ASSERT_TRUE(model) << model.error();
  const Document doc = readDocument(kModels / c.file);
  const Json& json = doc.json;
  // Joint name -> the inverse bind matrices the file gives it (column-major).
  std::vector<std::pair<std::string, glm::dmat4>> inverseBinds;
  for (const Json& skin : json.value("skins", Json::array())) {
    const std::vector<double> m = readAccessor(doc, skin["inverseBindMatrices"].get<size_t>());
    for (size_t k = 0; k < skin["joints"].size(); ++k) {
      glm::dmat4 ib;
      for (int col = 0; col < 4; ++col) {
        for (int r = 0; r < 4; ++r) ib[col][r] = m[16 * k + static_cast<size_t>(4 * col + r)];
      }
      inverseBinds.emplace_back(nodeName(json, skin["joints"][k].get<size_t>()), ib);
    }
  }
  std::set<std::string> rigidMeshNodes;  // mesh nodes without a skin
  for (size_t i = 0; i < json["nodes"].size(); ++i) {
    const Json& n = json["nodes"][i];
    if (n.contains("mesh") && !n.contains("skin")) rigidMeshNodes.insert(nodeName(json, i));
  }
  std::set<std::string> rigidSeen;
  for (uint32_t e = 0; e < model->palette.size(); ++e) {
    const std::string bone = paletteBoneName(*model, e);
    const glm::mat4& ib = model->palette[e].inverseBind;
    bool matched = false;
    for (const auto& [joint, m] : inverseBinds) matched = matched || (joint == bone && maxDiff(ib, m) < 1e-6);
    if (!matched) {
      // Not a skin joint with its inverse bind: a mesh node followed rigidly.
      EXPECT_LT(maxDiff(ib, glm::dmat4(1.0)), 1e-12) << "palette entry " << e << " (" << bone << ")";
      rigidSeen.insert(bone);
    }
  }
  // Every rigid mesh node has its entry, and no other node has an identity one.
  for (const std::string& n : rigidMeshNodes) EXPECT_TRUE(rigidSeen.count(n)) << "no palette entry for " << n;
  for (const std::string& n : rigidSeen) {
    bool meshNode = false;
    for (size_t i = 0; i < json["nodes"].size(); ++i) {
      meshNode = meshNode || (json["nodes"][i].contains("mesh") && nodeName(json, i) == n);
    }
    EXPECT_TRUE(meshNode) << n << " has an identity palette entry but is neither a joint nor a mesh node";
  }
  // Every vertex names palette entries that exist.
  for (size_t v = 0; v < model->mesh.vertices.size(); ++v) {
    for (size_t k = 0; k < model->mesh.influences; ++k) {
      if (model->mesh.weightsOf(v)[k] != 0.0f) {
        ASSERT_LT(model->mesh.jointsOf(v)[k], model->palette.size()) << "vertex " << v;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedModels, GltfModel, ::testing::ValuesIn(kModelCounts),
                         [](const ::testing::TestParamInfo<ModelCounts>& param) {
                           std::string name = std::filesystem::path(param.param.file).stem().string();
                           std::replace_if(
                               name.begin(), name.end(),
                               [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) == 0; }, '_');
                           return name;
                         });

// ---- SimpleSkin by hand ----
//
// From SimpleSkin.gltf (buffers[0] decoded with python):
// - nodes: 0 "skinned_mesh" (mesh 0, skin 0, no transform), 1 "joint0" (no
//   transform, child 2), 2 "joint1" (translation (0, 1, 0), rotation identity).
// - skins[0].joints = [1, 2]; inverseBindMatrices accessors[4]:
//   IB0 = identity, IB1 = translation (0, -1, 0) (column 3 = (0, -1, 0, 1)).
// - POSITION accessors[1]: vertex 2r = (0, r/2, 0), vertex 2r+1 = (1, r/2, 0), r = 0..4.
// - JOINTS_0 accessors[2]: (0, 1, 0, 0) for every vertex; WEIGHTS_0 accessors[3]:
//   rows r = 0..4 have (1 - r/4, r/4, 0, 0).
// - animations[0]: node 2 rotation, LINEAR; input accessors[5] = 0, 0.5, ..., 5.5
//   (12 keys); output accessors[6], (x, y, z, w) with x = y = 0 and (z, w):
//   (0, 1), (0.383, 0.924), (0.707, 0.707), (0.707, 0.707), (0.383, 0.924),
//   (0, 1), (0, 1), (-0.383, 0.924), (-0.707, 0.707), (-0.707, 0.707),
//   (-0.383, 0.924), (0, 1) (as float32: 0.38299999, 0.92400002, 0.70700002).
//   These are not quite unit (0.383^2 + 0.924^2 = 1.000465): normalised first.
//
// Joint 0's model matrix is the identity, so palette 0 = identity. Joint 1's
// is T(0, 1, 0) R(q(t)), palette 1 = T(0, 1, 0) R(q) T(0, -1, 0). A vertex p
// with weights (w0, w1):  p' = w0 p + w1 (R(q) (p - (0, 1, 0)) + (0, 1, 0)).
// q(t) between keys k and k+1 is slerp(q_k, q_k+1, (t - t_k) / 0.5) (the
// spec's formula, slerpSpec); before the first key and after the last the
// end key holds (here both are the identity).
struct SimpleSkinKey {
  double z, w;
};
constexpr SimpleSkinKey kSimpleSkinKeys[12] = {
    {0.0, 1.0},
    {double{0.383f}, double{0.924f}},
    {double{0.707f}, double{0.707f}},
    {double{0.707f}, double{0.707f}},
    {double{0.383f}, double{0.924f}},
    {0.0, 1.0},
    {0.0, 1.0},
    {-double{0.383f}, double{0.924f}},
    {-double{0.707f}, double{0.707f}},
    {-double{0.707f}, double{0.707f}},
    {-double{0.383f}, double{0.924f}},
    {0.0, 1.0},
};

DQuat simpleSkinRotation(double t) {
  auto key = [](size_t k) { return normalized(DQuat{0.0, 0.0, kSimpleSkinKeys[k].z, kSimpleSkinKeys[k].w}); };
  if (t <= 0.0) return key(0);
  if (t >= 5.5) return key(11);
  const size_t k = static_cast<size_t>(std::floor(t / 0.5));
  return slerpSpec(key(k), key(k + 1), (t - 0.5 * static_cast<double>(k)) / 0.5);
}

glm::dvec3 simpleSkinVertex(size_t v, double t) {
  const double row = static_cast<double>(v / 2);
  const glm::dvec3 p(static_cast<double>(v % 2), row / 2.0, 0.0);
  const double w1 = row / 4.0;
  const double w0 = 1.0 - w1;
  const glm::dvec3 joint1 = rotate(simpleSkinRotation(t), p - glm::dvec3(0.0, 1.0, 0.0)) + glm::dvec3(0.0, 1.0, 0.0);
  return w0 * p + w1 * joint1;
}

TEST(GltfSimpleSkin, SkinnedPositionsMatchTheHandDerivation) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "SimpleSkin/SimpleSkin.gltf");
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  ASSERT_EQ(runtime->vertexCount(), 10u);
  ASSERT_EQ(runtime->animations.size(), 1u);

  // A sanity check of the derivation itself: at t = 1.25 joint 1 is turned by
  // 90 degrees about z (keys 2 and 3 are both (0, 0, 0.707, 0.707)), so the
  // top vertex (1, 2, 0) goes to R90 (1, 1, 0) + (0, 1, 0) = (-1, 2, 0).
  EXPECT_LT(glm::length(simpleSkinVertex(9, 1.25) - glm::dvec3(-1.0, 2.0, 0.0)), 1e-12);

  // Bind pose: the positions of the file.
  Result<scene::PosedMesh> bind = scene::poseReference(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(bind) << bind.error();
  for (size_t v = 0; v < 10; ++v) {
    const glm::dvec3 p(static_cast<double>(v % 2), static_cast<double>(v / 2) / 2.0, 0.0);
    EXPECT_LT(maxDiff(bind->positions[v], p), 1e-6) << "vertex " << v;
  }

  // Before the first key, at keys, between keys (including between the two
  // equal keys at 1.0 and 1.5, and on the negative side), at and after the last.
  // Points off the middle of an interval (0.6, 1.6, 2.4, 3.9) tell slerp from nlerp.
  for (float t : {-1.0f, 0.0f, 0.25f, 0.5f, 0.6f, 0.75f, 1.0f, 1.25f, 1.6f, 2.25f, 2.4f, 3.0f, 3.75f, 3.9f, 4.1f, 5.25f,
                  5.5f, 7.0f}) {
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, 0, t);
    ASSERT_TRUE(posed) << posed.error();
    for (size_t v = 0; v < 10; ++v) {
      const glm::dvec3 expected = simpleSkinVertex(v, double{t});
      EXPECT_LT(maxDiff(posed->positions[v], expected), 1e-5)
          << "t " << t << " vertex " << v << ": got (" << posed->positions[v].x << ", " << posed->positions[v].y << ", "
          << posed->positions[v].z << "), expected (" << expected.x << ", " << expected.y << ", " << expected.z << ")";
    }
  }
}

// ---- CesiumMan: weights and the walk cycle ----

TEST(GltfCesiumMan, ReportsTheRenormalisedVertices) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(model) << model.error();
  // 210: vertices of WEIGHTS_0 (accessors[5]) whose sum differs from 1 by more
  // than 1e-6 (the same 210 for any tolerance from 1e-6 to 1e-3; README.md).
  const std::string notes = allNotes(*model);
  EXPECT_TRUE(std::any_of(model->importNotes.begin(), model->importNotes.end(), [](const std::string& n) {
    return n.find("210") != std::string::npos;
  })) << notes;
  // Renormalised: every vertex sums to 1.
  for (size_t v = 0; v < model->mesh.vertices.size(); ++v) {
    const auto w = model->mesh.weightsOf(v);
    EXPECT_NEAR(double{w[0]} + double{w[1]} + double{w[2]} + double{w[3]}, 1.0, 1e-5) << "vertex " << v;
  }
}

TEST(GltfCesiumMan, KeepWeightsKeepsTheFileWeights) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "CesiumMan/CesiumMan.gltf", {.keepWeights = true});
  ASSERT_TRUE(model) << model.error();
  const Document doc = readDocument(kModels / "CesiumMan/CesiumMan.gltf");
  const std::vector<double> fileWeights = readAccessor(doc, 5);  // WEIGHTS_0, VEC4 float
  ASSERT_EQ(model->mesh.vertices.size() * 4, fileWeights.size());
  size_t off = 0;
  for (size_t v = 0; v < model->mesh.vertices.size(); ++v) {
    const auto w = model->mesh.weightsOf(v);
    const double sum = double{w[0]} + double{w[1]} + double{w[2]} + double{w[3]};
    off += std::fabs(sum - 1.0) > 1e-3 ? 1 : 0;
    // At most four influences in the file: the same weights, maybe reordered.
    std::vector<double> got{w[0], w[1], w[2], w[3]};
    std::vector<double> want(fileWeights.begin() + static_cast<std::ptrdiff_t>(4 * v),
                             fileWeights.begin() + static_cast<std::ptrdiff_t>(4 * v + 4));
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    for (size_t k = 0; k < 4; ++k) ASSERT_NEAR(got[k], want[k], 1e-7) << "vertex " << v;
  }
  EXPECT_GT(off, 0u);
  EXPECT_EQ(off, 210u);  // the file's own count (python, tolerance 1e-3)
}

TEST(GltfCesiumMan, WalkCycleStaysFiniteAndBounded) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  ASSERT_EQ(runtime->animations.size(), 1u);
  // Every input accessor of the animation runs from 0 to 2 s.
  EXPECT_FLOAT_EQ(runtime->animations[0].duration, 2.0f);

  Result<scene::PosedMesh> bind = scene::poseReference(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(bind) << bind.error();
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const glm::vec3& p : bind->positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double diagonal = glm::length(hi - lo);
  // The bind pose (node 0's Z-up matrix applied) is about 0.31 x 1.51 x 1.14.
  ASSERT_GT(diagonal, 1.0);
  ASSERT_LT(diagonal, 3.0);

  // An independent skinning in python puts every vertex within 0.45 diagonals
  // of the centre at all times, the posed box diagonal at >= 0.84 of the bind
  // one, and moves some vertex by 0.41 diagonals: 2, 0.5 and 0.05 leave room.
  double farthest = 0.0;
  double moved = 0.0;
  for (int i = 0; i < 60; ++i) {
    const float t = 2.0f * static_cast<float>(i) / 59.0f;
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, 0, t);
    ASSERT_TRUE(posed) << posed.error();
    glm::dvec3 plo(1e30), phi(-1e30);
    for (size_t v = 0; v < posed->positions.size(); ++v) {
      const glm::dvec3 p(posed->positions[v]);
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << "t " << t << " vertex " << v;
      farthest = std::max(farthest, glm::length(p - centre));
      moved = std::max(moved, glm::length(p - glm::dvec3(bind->positions[v])));
      plo = glm::min(plo, p);
      phi = glm::max(phi, p);
    }
    EXPECT_GT(glm::length(phi - plo), 0.5 * diagonal) << "t " << t;
  }
  EXPECT_LE(farthest, 2.0 * diagonal);
  EXPECT_GT(moved, 0.05 * diagonal);
}

// The material's embedded JPEG: images[0] is a data URI whose SOF0 marker
// gives 1024 x 1024 (python: base64-decoded, markers walked); samplers[0] is
// magFilter 9729 (LINEAR), minFilter 9986 (NEAREST_MIPMAP_LINEAR), wrapS/T
// 10497 (REPEAT); the material has no baseColorFactor: (1, 1, 1, 1).
TEST(GltfCesiumMan, EmbeddedJpegTextureAndSampler) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(model) << model.error();
  ASSERT_EQ(model->materials.materials.size(), 1u);
  const scene::Material& m = model->materials.materials[0];
  EXPECT_EQ(m.name, "Cesium_Man-effect");
  EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
  ASSERT_TRUE(m.baseColorTexture);
  ASSERT_LT(*m.baseColorTexture, model->materials.textures.size());
  const scene::Texture& tex = model->materials.textures[*m.baseColorTexture];
  EXPECT_EQ(tex.width, 1024u);
  EXPECT_EQ(tex.height, 1024u);
  ASSERT_EQ(tex.rgba.size(), size_t{1024} * 1024 * 4);
  EXPECT_EQ(tex.sampler.magFilter, scene::TextureFilter::Linear);
  EXPECT_EQ(tex.sampler.minFilter, scene::TextureFilter::Nearest);
  EXPECT_EQ(tex.sampler.mipmapFilter, std::optional<scene::TextureFilter>(scene::TextureFilter::Linear));
  EXPECT_EQ(tex.sampler.wrapS, scene::TextureWrap::Repeat);
  EXPECT_EQ(tex.sampler.wrapT, scene::TextureWrap::Repeat);
  // A decoded picture, not a blank: many distinct colours, opaque.
  std::set<uint32_t> colours;
  bool opaque = true;
  for (size_t i = 0; i < tex.rgba.size(); i += 4 * 97) {
    colours.insert(uint32_t{tex.rgba[i]} | (uint32_t{tex.rgba[i + 1]} << 8) | (uint32_t{tex.rgba[i + 2]} << 16));
    opaque = opaque && tex.rgba[i + 3] == 255;
  }
  EXPECT_GT(colours.size(), 100u);
  EXPECT_TRUE(opaque);
  // One submesh drawing every index with that material.
  ASSERT_EQ(model->mesh.submeshes.size(), 1u);
  EXPECT_EQ(model->mesh.submeshes[0].firstIndex, 0u);
  EXPECT_EQ(model->mesh.submeshes[0].indexCount, model->mesh.indices.size());
  EXPECT_EQ(model->mesh.submeshes[0].material, std::optional<uint32_t>(0u));
}

// ---- BoxAnimated: a rigid node animation ----
//
// From BoxAnimated.gltf: scene nodes [3, 0]; node 0 (rotation (-0, -0, -0, -1),
// the identity) -> node 1 (no transform) -> node 2 (mesh 0 "inner", rotation
// (-0, -0, -0, -1)); node 3 (mesh 1 "outer", no transform, not animated).
// animations[0]:
//   node 2 rotation, LINEAR: times accessors[6] = 1.25, 2.5; values accessors[7] =
//     (-0, -0, -0, -1), (1, 0, 0, 4.4896593e-11) (a half turn about x);
//   node 0 translation, LINEAR: times accessors[8] = 0, 1.25, 2.5, 3.70833; values
//     accessors[9] = (0, 0, 0), (0, 2.52, 0), (0, 2.52, 0), (0, 0, 0).
// The dot product of the two rotation keys is -4.49e-11 < 0, so the spec's
// slerp takes the second key negated: a quarter turn at 1.875 s is about +x.
// Mesh 0's vertices at t are T0(t) R2(t) p for the positions p of accessors[2].
constexpr double kBoxRotationTimes[2] = {1.25, 2.5};
constexpr DQuat kBoxRotations[2] = {{-0.0, -0.0, -0.0, -1.0}, {1.0, 0.0, 0.0, double{4.4896593387466766e-11f}}};
constexpr double kBoxTranslationTimes[4] = {0.0, 1.25, 2.5, double{3.708329916000366f}};
constexpr double kBoxTranslationY[4] = {0.0, double{2.5199999809265137f}, double{2.5199999809265137f}, 0.0};

glm::dmat4 boxNode2Global(double t) {
  DQuat r;
  if (t <= kBoxRotationTimes[0]) {
    r = kBoxRotations[0];
  } else if (t >= kBoxRotationTimes[1]) {
    r = kBoxRotations[1];
  } else {
    r = slerpSpec(kBoxRotations[0], kBoxRotations[1],
                  (t - kBoxRotationTimes[0]) / (kBoxRotationTimes[1] - kBoxRotationTimes[0]));
  }
  double y = 0.0;
  if (t >= kBoxTranslationTimes[3]) {
    y = kBoxTranslationY[3];
  } else {
    for (size_t k = 0; k < 3; ++k) {
      if (t >= kBoxTranslationTimes[k] && t <= kBoxTranslationTimes[k + 1]) {
        const double s = (t - kBoxTranslationTimes[k]) / (kBoxTranslationTimes[k + 1] - kBoxTranslationTimes[k]);
        y = kBoxTranslationY[k] + s * (kBoxTranslationY[k + 1] - kBoxTranslationY[k]);
        break;
      }
    }
  }
  // Node 0: T(0, y, 0) times its (identity) rotation; node 1: identity; node 2: R.
  return trsMatrix(glm::dvec3(0.0, y, 0.0), DQuat{}, glm::dvec3(1.0)) * trsMatrix(glm::dvec3(0.0), r, glm::dvec3(1.0));
}

// The vertices (in order) that follow palette entry of bone `bone` alone.
std::vector<size_t> verticesOf(const scene::SkinnedModel& model, const std::string& bone) {
  std::vector<size_t> out;
  for (size_t v = 0; v < model.mesh.vertices.size(); ++v) {
    if (model.mesh.weightsOf(v)[0] == 1.0f && paletteBoneName(model, model.mesh.jointsOf(v)[0]) == bone) out.push_back(v);
  }
  return out;
}

TEST(GltfBoxAnimated, TheAnimatedNodeMovesItsMeshAsTheKeysSay) {
  const auto path = kModels / "BoxAnimated/BoxAnimated.gltf";
  Result<scene::SkinnedModel> model = loadGltfModel(path);
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  const Document doc = readDocument(path);
  const std::vector<double> inner = readAccessor(doc, 2);  // mesh 0 POSITION, 96 vertices
  const std::vector<double> outer = readAccessor(doc, 5);  // mesh 1 POSITION, 224 vertices

  const std::vector<size_t> innerVertices = verticesOf(*model, "node 2");
  const std::vector<size_t> outerVertices = verticesOf(*model, "node 3");
  ASSERT_EQ(innerVertices.size(), 96u);
  ASSERT_EQ(outerVertices.size(), 224u);
  // Bind positions are the mesh's own (node-local) positions.
  for (size_t i = 0; i < innerVertices.size(); ++i) {
    const glm::dvec3 p(inner[3 * i], inner[3 * i + 1], inner[3 * i + 2]);
    ASSERT_LT(maxDiff(model->mesh.vertices[innerVertices[i]].position, p), 1e-7) << "inner vertex " << i;
  }

  // A sanity check of the derivation: at 1.875 s the box is a quarter turn
  // about +x and lifted by 2.52: (0, 0, 1) goes to (0, 2.52 - 1, 0).
  EXPECT_LT(glm::length(transformPoint(boxNode2Global(1.875), {0.0, 0.0, 1.0}) - glm::dvec3(0.0, 1.52, 0.0)), 1e-6);

  for (float t : {-0.5f, 0.0f, 0.625f, 1.25f, 1.5f, 1.875f, 2.2f, 2.5f, 3.1f, 3.70833f, 5.0f}) {
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, 0, t);
    ASSERT_TRUE(posed) << posed.error();
    const glm::dmat4 global = boxNode2Global(double{t});
    for (size_t i = 0; i < innerVertices.size(); ++i) {
      const glm::dvec3 p(inner[3 * i], inner[3 * i + 1], inner[3 * i + 2]);
      const glm::dvec3 expected = transformPoint(global, p);
      const glm::vec3& got = posed->positions[innerVertices[i]];
      ASSERT_LT(maxDiff(got, expected), 1e-5)
          << "t " << t << " inner vertex " << i << ": got (" << got.x << ", " << got.y << ", " << got.z
          << "), expected (" << expected.x << ", " << expected.y << ", " << expected.z << ")";
    }
    // Node 3 is not animated and has no transform: its mesh stays put.
    for (size_t i = 0; i < outerVertices.size(); ++i) {
      const glm::dvec3 p(outer[3 * i], outer[3 * i + 1], outer[3 * i + 2]);
      ASSERT_LT(maxDiff(posed->positions[outerVertices[i]], p), 1e-6) << "t " << t << " outer vertex " << i;
    }
  }
}

// ---- InterpolationTest_missing_image ----

TEST(GltfMissingImage, LoadsWithANoteAndKeepsTheFactor) {
  Result<scene::SkinnedModel> model = loadGltfModel(kModels / "InterpolationTest/InterpolationTest_missing_image.gltf");
  ASSERT_TRUE(model) << model.error();
  EXPECT_CONTAINS(allNotes(*model), "l.jpg");
  // materials[9] "Material.009" names textures[0] -> images[0] "l.jpg" and has
  // no baseColorFactor (glTF's default (1, 1, 1, 1)); materials 0..8 have
  // (0.8, 0.8, 0.8, 1) (0.800000011920929 in the file).
  ASSERT_EQ(model->materials.materials.size(), 10u);
  for (const scene::Material& m : model->materials.materials) {
    EXPECT_FALSE(m.baseColorTexture) << m.name;
    const glm::vec4 expected = m.name == "Material.009" ? glm::vec4(1.0f) : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    EXPECT_EQ(m.baseColorFactor, expected) << m.name;
  }
  EXPECT_TRUE(std::any_of(model->materials.materials.begin(), model->materials.materials.end(),
                          [](const scene::Material& m) { return m.name == "Material.009"; }));
  EXPECT_TRUE(model->materials.textures.empty());
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  EXPECT_TRUE(runtime) << runtime.error();

  // Apart from the image, the same file as InterpolationTest.gltf, which has
  // no such note.
  Result<scene::SkinnedModel> plain = loadGltfModel(kModels / "InterpolationTest/InterpolationTest.gltf");
  ASSERT_TRUE(plain) << plain.error();
  EXPECT_EQ(allNotes(*plain).find("l.jpg"), std::string::npos) << allNotes(*plain);
  ASSERT_EQ(plain->mesh.vertices.size(), model->mesh.vertices.size());
  for (size_t v = 0; v < model->mesh.vertices.size(); ++v) {
    ASSERT_EQ(plain->mesh.vertices[v].position, model->mesh.vertices[v].position) << "vertex " << v;
  }
  EXPECT_EQ(plain->mesh.indices, model->mesh.indices);
  ASSERT_EQ(plain->mesh.submeshes.size(), model->mesh.submeshes.size());
  for (size_t s = 0; s < model->mesh.submeshes.size(); ++s) {
    EXPECT_EQ(plain->mesh.submeshes[s].material, model->mesh.submeshes[s].material) << "submesh " << s;
  }
}

}  // namespace
}  // namespace skinview::model
