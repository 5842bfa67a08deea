// Compressed glTF meshes: EXT_meshopt_compression (libmeshoptimizer) and
// KHR_draco_mesh_compression (libdraco), read from the test character's
// committed forms (tests/data/character, made by its make.sh with gltfpack
// and glTF-Transform): each holds what the plain character holds and poses
// like it within the quantisation error; every broken field and corrupt
// stream fails naming the buffer view or primitive and the extension.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_small_documents.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

const std::filesystem::path kCharacter = std::filesystem::path(SKINVIEW_SOURCE_DIR "/tests/data/character");

struct Form {
  const char* file;
  const char* extension;  // the one the file requires
};
// The plain character, then its compressed forms.
const Form kPlain{"character.glb", ""};
const Form kForms[] = {{"character-gltfpack.glb", "EXT_meshopt_compression"},
                       {"character-meshopt.gltf", "EXT_meshopt_compression"},
                       {"character-draco.glb", "KHR_draco_mesh_compression"}};

scene::SkinnedModel loadForm(const Form& form) {
  auto m = model::loadGltfModel(kCharacter / form.file);
  EXPECT_TRUE(m) << m.error();
  return m ? std::move(*m) : scene::SkinnedModel{};
}

Json formJson(const Form& form) {
  const std::filesystem::path path = kCharacter / form.file;
  if (path.extension() == ".glb") return splitGlb(readBytes(path)).json;
  std::ifstream in(path);
  return Json::parse(in);
}

// The largest distance from a point of `a` to its nearest point in `b`.
double directedHausdorff(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  double worst = 0;
  for (const glm::dvec3& p : a) {
    double best = INFINITY;
    for (const glm::dvec3& q : b) best = std::min(best, glm::dot(p - q, p - q));
    worst = std::max(worst, best);
  }
  return std::sqrt(worst);
}

double hausdorff(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  return std::max(directedHausdorff(a, b), directedHausdorff(b, a));
}

scene::PosedMesh posed(const scene::SkinnedModel& m, float t) {
  auto runtime = scene::buildSkinnedRuntime(m);
  EXPECT_TRUE(runtime) << runtime.error();
  if (!runtime) return {};
  auto pose = scene::poseReference(*runtime, 0, t);
  EXPECT_TRUE(pose) << pose.error();
  return pose ? std::move(*pose) : scene::PosedMesh{};
}

// The largest angle (degrees) between a normal of `b` and the closest
// normal among the vertices of `a` within `radius` of its position.
double worstNormalAngle(const scene::PosedMesh& a, const scene::PosedMesh& b, double radius) {
  double worst = 0;
  for (size_t i = 0; i < b.positions.size(); ++i) {
    double best = -1;
    for (size_t j = 0; j < a.positions.size(); ++j) {
      if (glm::distance(glm::dvec3(a.positions[j]), glm::dvec3(b.positions[i])) > radius) continue;
      best = std::max(best, glm::dot(glm::normalize(glm::dvec3(a.normals[j])), glm::normalize(glm::dvec3(b.normals[i]))));
    }
    worst = std::max(worst, std::acos(std::clamp(best, -1.0, 1.0)) * 180.0 / M_PI);
  }
  return worst;
}

std::vector<glm::dvec3> toDouble(const std::vector<glm::vec3>& v) { return {v.begin(), v.end()}; }

// Each triangle's centroid, from posed positions: a wrong index moves one
// even when every vertex is right. Degenerate triangles (gltfpack drops
// them) are left out.
std::vector<glm::dvec3> centroids(const scene::SkinnedModel& m, const std::vector<glm::vec3>& posed) {
  std::vector<glm::dvec3> out;
  for (size_t i = 0; i + 2 < m.mesh.indices.size(); i += 3) {
    const glm::dvec3 a(posed[m.mesh.indices[i]]), b(posed[m.mesh.indices[i + 1]]), c(posed[m.mesh.indices[i + 2]]);
    if (glm::length(glm::cross(b - a, c - a)) < 1e-10) continue;
    out.push_back((a + b + c) / 3.0);
  }
  return out;
}

TEST(GltfCompression, EachFormIsReallyCompressed) {
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.file);
    const Json doc = formJson(form);
    ASSERT_TRUE(doc.contains("extensionsRequired"));
    const auto& required = doc["extensionsRequired"];
    EXPECT_NE(std::find(required.begin(), required.end(), form.extension), required.end()) << required.dump();
  }
}

TEST(GltfCompression, EachFormHoldsWhatThePlainCharacterHolds) {
  const scene::SkinnedModel plain = loadForm(kPlain);
  ASSERT_EQ(plain.morphs.size(), 1u);
  ASSERT_EQ(plain.morphs[0].targets.size(), 2u);
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.file);
    const scene::SkinnedModel m = loadForm(form);
    EXPECT_EQ(allNotes(m).find("compress"), std::string::npos) << allNotes(m);
    // gltfpack drops the few degenerate triangles of the limb tubes' ends.
    EXPECT_GE(m.mesh.indices.size(), plain.mesh.indices.size() * 99 / 100);
    EXPECT_LE(m.mesh.indices.size(), plain.mesh.indices.size());
    ASSERT_EQ(m.morphs.size(), 1u);
    ASSERT_EQ(m.morphs[0].targets.size(), 2u);
    EXPECT_EQ(m.morphs[0].targets[0].name, "cheeks");
    EXPECT_EQ(m.morphs[0].targets[1].name, "nose");
    EXPECT_FALSE(m.morphs[0].targets[0].normals.empty());
    ASSERT_EQ(m.materials.materials.size(), plain.materials.materials.size());
    const auto hair = std::find_if(m.materials.materials.begin(), m.materials.materials.end(),
                                   [](const scene::Material& x) { return x.name == "hair"; });
    ASSERT_NE(hair, m.materials.materials.end());
    EXPECT_EQ(hair->alphaMode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(hair->alphaCutoff, 0.5f);
    EXPECT_TRUE(hair->doubleSided);
    ASSERT_EQ(m.animations.size(), 1u);
    EXPECT_EQ(m.animations[0].morphTracks.size(), 1u);
    // gltfpack resamples the animation (30 keys a second); glTF-Transform keeps the keys.
    if (std::string(form.file) != "character-gltfpack.glb") {
      EXPECT_EQ(totalKeys(m.animations[0]), totalKeys(plain.animations[0]));
    }
  }
}

// Positions 14-bit quantised over the character's 1.87 m (0.11 mm a step)
// by all three, normals and morph deltas 8 to 10 bits, rotations 12 to 16
// bits: every posed vertex and triangle is within a millimetre of the plain
// one (measured: 0.08 to 0.35 mm), every normal within 5 degrees (measured:
// 0.1 to 4.2, the most where 8-bit morph normal deltas add up). Skipping the
// octahedral filter makes normals 125 degrees off; leaving out the morph
// moves the nose by 4 cm.
TEST(GltfCompression, EachFormPosesLikeThePlainCharacterWithinTheQuantisationError) {
  const scene::SkinnedModel plain = loadForm(kPlain);
  constexpr double kTolerance = 1e-3;     // metres
  constexpr double kNormalDegrees = 5.0;  // 8-bit normals (1.6 degrees) plus 8-bit morph normal deltas
  for (const Form& form : kForms) {
    SCOPED_TRACE(form.file);
    const scene::SkinnedModel m = loadForm(form);
    for (const float t : {0.0f, 0.35f, 1.0f, 1.6f}) {
      SCOPED_TRACE("t = " + std::to_string(t));
      const scene::PosedMesh pa = posed(plain, t), pb = posed(m, t);
      const std::vector<glm::vec3>&a = pa.positions, &b = pb.positions;
      ASSERT_FALSE(a.empty());
      ASSERT_FALSE(b.empty());
      const double vertices = hausdorff(toDouble(a), toDouble(b));
      const double triangles = hausdorff(centroids(plain, a), centroids(m, b));
      const double normals = worstNormalAngle(pa, pb, kTolerance);
      EXPECT_LT(vertices, kTolerance);
      EXPECT_LT(triangles, kTolerance);
      EXPECT_LT(normals, kNormalDegrees);
      // The morph weights are animated: at t = 0.35 the head is morphed, and
      // leaving the morph out would move the nose by centimetres.
      std::cout << form.file << " t=" << t << ": vertices within " << vertices << " m, triangles within "
                << triangles << " m, normals within " << normals << " degrees\n";
    }
  }
}

// ---- broken files: each named by its element and the extension ----

Result<scene::SkinnedModel> loadGlb(const GlbParts& parts) {
  const std::vector<uint8_t> glb = glbBytes(parts.json, parts.bin);
  return model::parseGltfModel(asBytes(glb), kCharacter, "broken.glb");
}

GlbParts formParts(const char* file) { return splitGlb(readBytes(kCharacter / file)); }

// The first buffer view of the meshopt file with `mode` (and `filter`).
size_t meshoptView(const Json& doc, const std::string& mode) {
  for (size_t v = 0; v < doc["bufferViews"].size(); ++v) {
    const Json& view = doc["bufferViews"][v];
    if (view.contains("extensions") && view["extensions"]["EXT_meshopt_compression"]["mode"] == mode) return v;
  }
  ADD_FAILURE() << "no meshopt view of mode " << mode;
  return 0;
}

void expectFailure(const Result<scene::SkinnedModel>& m, std::initializer_list<std::string> fragments) {
  ASSERT_FALSE(m) << "loaded a broken file";
  EXPECT_EQ(m.error().rfind("broken.glb: ", 0), 0u) << m.error();
  for (const std::string& f : fragments) EXPECT_CONTAINS(m.error(), f);
}

TEST(GltfCompressionErrors, CorruptMeshoptDataIsNamedWithItsBufferView) {
  for (const char* mode : {"ATTRIBUTES", "TRIANGLES"}) {
    SCOPED_TRACE(mode);
    GlbParts parts = formParts("character-gltfpack.glb");
    const size_t v = meshoptView(parts.json, mode);
    const Json& ext = parts.json["bufferViews"][v]["extensions"]["EXT_meshopt_compression"];
    const size_t at = ext.value("byteOffset", size_t{0});
    parts.bin[at] = 0xff;  // the stream's header byte: no codec version
    expectFailure(loadGlb(parts), {"bufferViews[" + std::to_string(v) + "].extensions.EXT_meshopt_compression",
                                   "is corrupt", "libmeshoptimizer"});
  }
}

TEST(GltfCompressionErrors, ANewerVertexCodecIsNamedNotCalledCorrupt) {
  GlbParts parts = formParts("character-gltfpack.glb");
  const size_t v = meshoptView(parts.json, "ATTRIBUTES");
  parts.bin[parts.json["bufferViews"][v]["extensions"]["EXT_meshopt_compression"].value("byteOffset", size_t{0})] = 0xa1;
  expectFailure(loadGlb(parts), {"bufferViews[" + std::to_string(v) + "].extensions.EXT_meshopt_compression: the "
                                 "ATTRIBUTES data is in version 1 of meshoptimizer's vertex codec; the system's "
                                 "libmeshoptimizer 0.18 decodes version 0 only"});
}

TEST(GltfCompressionErrors, TruncatedMeshoptDataIsNamedWithItsBufferView) {
  GlbParts parts = formParts("character-gltfpack.glb");
  const size_t v = meshoptView(parts.json, "ATTRIBUTES");
  Json& ext = parts.json["bufferViews"][v]["extensions"]["EXT_meshopt_compression"];
  ext["byteLength"] = ext["byteLength"].get<size_t>() / 2;
  expectFailure(loadGlb(parts), {"bufferViews[" + std::to_string(v) + "].extensions.EXT_meshopt_compression", "corrupt"});
}

TEST(GltfCompressionErrors, MeshoptFieldsOutsideTheSpecificationAreRefusedBeforeDecoding) {
  struct Case {
    const char* name;
    std::function<void(Json& ext, Json& view)> breakIt;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {"mode", [](Json& e, Json&) { e["mode"] = "QUADS"; }, ".mode: \"QUADS\" is not ATTRIBUTES, TRIANGLES or INDICES"},
      {"filter", [](Json& e, Json&) { e["filter"] = "COLOR"; }, ".filter: \"COLOR\" is not NONE"},
      {"stride", [](Json& e, Json&) { e["byteStride"] = 6; }, ".byteStride: 6 is not a multiple of 4"},
      {"count", [](Json& e, Json&) { e["count"] = e["count"].get<int>() + 1; }, "but the buffer view's byteLength is"},
      {"missing", [](Json& e, Json&) { e.erase("count"); }, ".count: is missing"},
      {"negative", [](Json& e, Json&) { e["byteOffset"] = -4; }, ".byteOffset: is not an unsigned integer"},
      {"source", [](Json& e, Json&) { e["byteOffset"] = 1 << 30; }, "lie outside buffers[0]"},
      {"fallback source", [](Json& e, Json&) { e["buffer"] = 1; }, ".buffer: buffers[1] is a fallback buffer"},
      {"octahedral", [](Json& e, Json&) { e["filter"] = "OCTAHEDRAL"; e["byteStride"] = 12; },
       ".filter: OCTAHEDRAL needs byteStride 4 or 8"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    GlbParts parts = formParts("character-gltfpack.glb");
    const size_t v = meshoptView(parts.json, "ATTRIBUTES");
    Json& view = parts.json["bufferViews"][v];
    c.breakIt(view["extensions"]["EXT_meshopt_compression"], view);
    expectFailure(loadGlb(parts), {"bufferViews[" + std::to_string(v) + "].extensions.EXT_meshopt_compression", c.fragment});
  }
}

TEST(GltfCompressionErrors, AViewIntoTheFallbackBufferMustBeCompressed) {
  GlbParts parts = formParts("character-gltfpack.glb");
  const size_t v = meshoptView(parts.json, "ATTRIBUTES");
  parts.json["bufferViews"][v].erase("extensions");
  expectFailure(loadGlb(parts), {"bufferViews[" + std::to_string(v) + "]: lies in buffers[1], an EXT_meshopt_compression "
                                 "fallback buffer, which holds no data"});
}

TEST(GltfCompressionErrors, AnImageInTheFallbackBufferIsRefusedBeforeTinygltfReadsIt) {
  GlbParts parts = formParts("character-gltfpack.glb");
  const size_t v = meshoptView(parts.json, "ATTRIBUTES");
  ASSERT_FALSE(parts.json["images"].empty());
  parts.json["images"][0]["bufferView"] = v;
  expectFailure(loadGlb(parts), {"images[0].bufferView: bufferViews[" + std::to_string(v) + "] lies in buffers[1]",
                                 "fallback buffer"});
}

TEST(GltfCompressionErrors, TheDecompressedBytesHaveALimit) {
  for (const char* file : {"character-gltfpack.glb", "character-draco.glb"}) {
    SCOPED_TRACE(file);
    model::GltfLoadOptions options;
    options.limits.maxDecompressedBytes = 4096;
    auto m = model::loadGltfModel(kCharacter / file, options);
    ASSERT_FALSE(m);
    EXPECT_CONTAINS(m.error(), "would take the decompressed data past 4096 bytes, the limit");
  }
}

// The draco character's first compressed primitive and its extension object.
struct DracoPrimitive {
  GlbParts parts;
  size_t mesh = 0;
  Json& prim() { return parts.json["meshes"][mesh]["primitives"][0]; }
  Json& ext() { return prim()["extensions"]["KHR_draco_mesh_compression"]; }
  std::string where() const { return "meshes[" + std::to_string(mesh) + "].primitives[0].extensions.KHR_draco_mesh_compression"; }
};

DracoPrimitive dracoPrimitive() {
  DracoPrimitive d{formParts("character-draco.glb"), 0};
  EXPECT_TRUE(d.prim()["extensions"].contains("KHR_draco_mesh_compression"));
  return d;
}

TEST(GltfCompressionErrors, CorruptDracoDataIsNamedWithItsPrimitive) {
  DracoPrimitive d = dracoPrimitive();
  const Json& view = d.parts.json["bufferViews"][d.ext()["bufferView"].get<size_t>()];
  const size_t at = view.value("byteOffset", size_t{0});
  for (size_t i = 0; i < 5; ++i) d.parts.bin[at + i] = 'X';  // "DRACO", the stream's magic
  expectFailure(loadGlb(d.parts), {d.where() + ": the draco data is corrupt: libdraco says"});
}

TEST(GltfCompressionErrors, ACutDracoStreamFailsNamingItsPrimitive) {
  DracoPrimitive d = dracoPrimitive();
  Json& view = d.parts.json["bufferViews"][d.ext()["bufferView"].get<size_t>()];
  view["byteLength"] = view["byteLength"].get<size_t>() / 2;
  expectFailure(loadGlb(d.parts), {d.where() + ": the draco data is corrupt"});
}

TEST(GltfCompressionErrors, DracoFieldsThatDoNotMatchTheStreamAreNamed) {
  struct Case {
    const char* name;
    std::function<void(DracoPrimitive&)> breakIt;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {"attribute id", [](DracoPrimitive& d) { d.ext()["attributes"]["POSITION"] = 99; },
       ".attributes.POSITION: the draco mesh has no attribute with id 99"},
      {"attribute not in the primitive", [](DracoPrimitive& d) { d.ext()["attributes"]["TEXCOORD_5"] = 0; },
       ".attributes.TEXCOORD_5: the primitive has no attribute TEXCOORD_5"},
      {"count", [](DracoPrimitive& d) {
         const size_t a = d.prim()["attributes"]["POSITION"].get<size_t>();
         d.parts.json["accessors"][a]["count"] = d.parts.json["accessors"][a]["count"].get<size_t>() + 1;
       },
       ".attributes.POSITION: accessors["},
      {"components", [](DracoPrimitive& d) { d.ext()["attributes"]["JOINTS_0"] = d.ext()["attributes"]["POSITION"]; },
       ".attributes.JOINTS_0: the draco attribute has 3 components per point, the accessor 4"},
      {"indices", [](DracoPrimitive& d) { d.prim().erase("indices"); }, ": the primitive has no indices"},
      {"buffer view", [](DracoPrimitive& d) { d.ext()["bufferView"] = 999; }, ".bufferView: bufferView 999 does not exist"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    DracoPrimitive d = dracoPrimitive();
    c.breakIt(d);
    expectFailure(loadGlb(d.parts), {d.where() + c.fragment});
  }
}

TEST(GltfCompressionErrors, ADracoExtensionThatIsNotAnObjectLeavesItsAccessorsEmpty) {
  // tinygltf drops an extension value that is not an object: the indices,
  // which only draco could fill, are what is missing.
  DracoPrimitive d = dracoPrimitive();
  d.ext() = 3;
  expectFailure(loadGlb(d.parts), {"(meshes[0].primitives[0].indices): has no bufferView, and no "
                                   "KHR_draco_mesh_compression data fills it"});
}

TEST(GltfCompressionErrors, TheDracoPlaceholderViewIsNeverReadAsData) {
  // An accessor pointed at the buffer view the loader adds for tinygltf's
  // sake (draco indices have none) is refused, not read.
  DracoPrimitive d = dracoPrimitive();
  const size_t views = d.parts.json["bufferViews"].size();
  const size_t a = d.prim()["attributes"]["TEXCOORD_0"].get<size_t>();
  d.ext()["attributes"].erase("TEXCOORD_0");  // no longer filled by draco
  d.parts.json["accessors"][a]["bufferView"] = views;  // the placeholder's index
  expectFailure(loadGlb(d.parts), {"accessors[" + std::to_string(a) + "]"});
}

}  // namespace
}  // namespace skinview::testing::gltf
