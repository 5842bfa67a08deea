// Our vs_1_1 skinning shaders, run by the vs11 interpreter on the batched
// vertex stream with an identity view-projection, give the C++ reference
// skinner's positions (within 1e-5 of the model's size) for the arm, the
// 64-bone chain split into batches, and every skinned glTF model; the DX8
// D3DCOLOR shader and the DX9 UBYTE4 shader give identical outputs.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "tests/model/gltf_ribbon_model.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace skinview::vsskin {
namespace {

const std::string kShaders = std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/";

struct Check {
  double maxError = 0.0;  // model units
  double diagonal = 0.0;
};

Check compareWithReference(const SkinningShader& shader, const scene::SkinnedRuntime& r, std::optional<size_t> anim, float t) {
  Result<PreparedMesh> mesh = prepareMesh(shader, r);
  EXPECT_TRUE(mesh) << mesh.error();
  if (!mesh) return {};
  auto palette = scene::samplePalette(r, anim, t);
  auto posed = scene::poseReference(r, anim, t);
  EXPECT_TRUE(palette && posed);
  SceneConstants scene;  // identity view and projection: oPos is the model-space position
  const std::vector<vs11::VertexOutputs> out = runShaderOnCpu(shader, *mesh, *palette, scene);
  Check c;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : posed->positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  c.diagonal = glm::length(glm::dvec3(hi - lo));
  for (size_t v = 0; v < out.size(); ++v) {
    const glm::vec3& want = posed->positions[mesh->batched.sourceVertex[v]];
    const glm::dvec3 got(out[v].pos.x, out[v].pos.y, out[v].pos.z);
    c.maxError = std::max(c.maxError, glm::length(got - glm::dvec3(want)));
    EXPECT_EQ(out[v].pos.w, 1.0f);
  }
  return c;
}

SkinningShader load(const std::string& name, uint32_t constants = 96) {
  Result<SkinningShader> s = loadSkinningShader(kShaders + name, std::nullopt, constants);
  EXPECT_TRUE(s) << s.error();
  return std::move(s).value();
}

scene::SkinnedRuntime runtimeOf(const scene::SkinnedModel& m) {
  Result<scene::SkinnedRuntime> r = scene::buildSkinnedRuntime(m);
  EXPECT_TRUE(r) << r.error();
  return std::move(r).value();
}

TEST(InterpreterSkinning, ArmWithEveryShaderThatFits) {
  const scene::SkinnedRuntime arm = runtimeOf(scene::makeArmModel());
  const uint32_t needed = maxInfluences(arm);
  for (const char* name : {"skin1_dx9.vsh", "skin2_dx9.vsh", "skin3_dx9.vsh", "skin4_dx9.vsh", "skin2_dx8.vsh", "skin4_dx8.vsh"}) {
    const SkinningShader s = load(name);
    if (s.interface.influences < needed) {
      EXPECT_FALSE(prepareMesh(s, arm)) << name << " must refuse a model needing " << needed;
      continue;
    }
    for (float t : {0.0f, 1.3f, 2.0f, 3.1f}) {
      const Check c = compareWithReference(s, arm, size_t{0}, t);
      EXPECT_LE(c.maxError, 1e-5 * c.diagonal) << name << " at " << t;
    }
  }
}

TEST(InterpreterSkinning, ChainRigSplitIntoBatchesMatchesTheReference) {
  const scene::SkinnedRuntime chain = runtimeOf(scene::makeChainRig(64));
  for (uint32_t constants : {96u, 256u}) {
    const SkinningShader s = load("skin2_dx9.vsh", constants);
    Result<PreparedMesh> mesh = prepareMesh(s, chain);
    ASSERT_TRUE(mesh) << mesh.error();
    EXPECT_EQ(mesh->batched.batches.size() > 1, constants == 96u);
    for (float t : {0.0f, 0.45f, 1.7f}) {
      const Check c = compareWithReference(s, chain, size_t{0}, t);
      EXPECT_LE(c.maxError, 1e-5 * c.diagonal) << constants << " constants at " << t;
    }
  }
}

TEST(InterpreterSkinning, Dx8D3DColorAndDx9UByte4GiveIdenticalOutputs) {
  const scene::SkinnedRuntime arm = runtimeOf(scene::makeArmModel());
  const SkinningShader dx8 = load("skin4_dx8.vsh");
  const SkinningShader dx9 = load("skin4_dx9.vsh");
  auto m8 = prepareMesh(dx8, arm);
  auto m9 = prepareMesh(dx9, arm);
  ASSERT_TRUE(m8 && m9);
  auto palette = scene::samplePalette(arm, size_t{0}, 1.5f);
  ASSERT_TRUE(palette);
  SceneConstants scene;
  scene.towardLight = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
  scene.diffuse = glm::vec4(0.8f, 0.6f, 0.5f, 0.0f);
  scene.ambient = glm::vec4(0.2f, 0.2f, 0.25f, 1.0f);
  const auto o8 = runShaderOnCpu(dx8, *m8, *palette, scene);
  const auto o9 = runShaderOnCpu(dx9, *m9, *palette, scene);
  ASSERT_EQ(o8.size(), o9.size());
  for (size_t v = 0; v < o8.size(); ++v) {
    ASSERT_EQ(o8[v].pos.x, o9[v].pos.x) << v;
    ASSERT_EQ(o8[v].pos.y, o9[v].pos.y) << v;
    ASSERT_EQ(o8[v].d0.x, o9[v].d0.x) << v;
    ASSERT_EQ(o8[v].t[0].y, o9[v].t[0].y) << v;
  }
}

// The ribbon of tests/model/gltf_ribbon_model.hpp with `joints` influences
// on every vertex (two JOINTS_n/WEIGHTS_n sets from five).
scene::SkinnedRuntime ribbonRuntime(uint32_t joints) {
  const testing::gltf::Builder ribbon = testing::gltf::makeRibbonGltf(joints, 17, 20.0f);
  const std::string text = testing::gltf::gltfText(ribbon.doc, ribbon.bin);
  Result<scene::SkinnedModel> model = model::parseGltfModel(testing::gltf::asBytes(text), ".", "ribbon.gltf");
  EXPECT_TRUE(model) << model.error();
  return runtimeOf(*model);
}

// Our eight-bone shader, two registers of weights and of indices, skins
// ribbons of five to eight influences per vertex as the reference does; the
// four-bone shader refuses them.
TEST(InterpreterSkinning, EightBoneShaderSkinsEveryInfluence) {
  const SkinningShader eight = load("skin8_dx9.vsh");
  ASSERT_EQ(eight.interface.influences, 8u);
  ASSERT_EQ(eight.interface.weightsInput2, 4u);
  ASSERT_EQ(eight.interface.indicesInput2, 5u);
  for (uint32_t joints : {5u, 6u, 8u}) {
    const scene::SkinnedRuntime r = ribbonRuntime(joints);
    ASSERT_EQ(maxInfluences(r), joints);
    EXPECT_FALSE(prepareMesh(load("skin4_dx9.vsh"), r)) << joints;
    for (float t : {0.0f, 0.5f, 1.0f}) {
      const Check c = compareWithReference(eight, r, size_t{0}, t);
      EXPECT_LE(c.maxError, 1e-5 * c.diagonal) << joints << " joints at " << t;
    }
  }
  // A model of fewer bones on the eight-bone shader: the other slots weigh 0.
  const scene::SkinnedRuntime arm = runtimeOf(scene::makeArmModel());
  for (float t : {0.0f, 1.3f}) {
    const Check c = compareWithReference(eight, arm, size_t{0}, t);
    EXPECT_LE(c.maxError, 1e-5 * c.diagonal) << "arm at " << t;
  }
}

// The stream's layout past four bones: four weights in the first register,
// the rest in the second (none with five), bones 4 to 7 in the second index
// register, at the locations of BLENDWEIGHT1 and BLENDINDICES1.
TEST(InterpreterSkinning, SecondRegistersCarryBonesFourToSeven) {
  SkinningShader five = load("skin8_dx9.vsh");
  for (uint32_t influences : {5u, 8u}) {
    SCOPED_TRACE(influences);
    five.interface.influences = influences;
    five.interface.weightsInput2 = influences > 5 ? std::optional<uint32_t>(4) : std::nullopt;
    const scene::SkinnedRuntime r = ribbonRuntime(influences);
    Result<PreparedMesh> mesh = prepareMesh(five, r);
    ASSERT_TRUE(mesh) << mesh.error();
    const auto find = [&](AttributeRole role) -> const StreamAttribute* {
      for (const StreamAttribute& a : mesh->stream.attributes) {
        if (a.role == role) return &a;
      }
      return nullptr;
    };
    ASSERT_NE(find(AttributeRole::Weights), nullptr);
    EXPECT_EQ(find(AttributeRole::Weights)->format, AttributeFormat::Float4);
    const StreamAttribute* w2 = find(AttributeRole::Weights2);
    const StreamAttribute* i2 = find(AttributeRole::Indices2);
    ASSERT_NE(i2, nullptr);
    EXPECT_EQ(i2->location, 25u);  // BLENDINDICES1
    EXPECT_EQ(i2->format, AttributeFormat::Rgba8UScaled);
    if (influences == 5) {
      EXPECT_EQ(w2, nullptr);
    } else {
      ASSERT_NE(w2, nullptr);
      EXPECT_EQ(w2->location, 24u);  // BLENDWEIGHT1
      EXPECT_EQ(w2->format, AttributeFormat::Float3);
    }
    // Vertex 0's bones 4.. in the second index register, its weights 4..6 in the second weights.
    const BatchedMesh& b = mesh->batched;
    const uint8_t* v0 = mesh->stream.bytes.data();
    for (uint32_t k = 4; k < influences; ++k) EXPECT_EQ(v0[i2->offset + (k - 4)], b.localJoints[k]) << k;
    if (w2) {
      float w[3];
      std::memcpy(w, v0 + w2->offset, sizeof(w));
      for (uint32_t k = 4; k < 7; ++k) EXPECT_EQ(w[k - 4], b.weights[k]) << k;
    }
  }
}

TEST(InterpreterSkinning, SharedGltfModels) {
  const std::string models = std::string(SKINVIEW_SOURCE_DIR) + "/../shared/models/";
  for (const char* file : {"CesiumMan/CesiumMan.gltf", "RiggedSimple/RiggedSimple.gltf", "SimpleSkin/SimpleSkin.gltf"}) {
    Result<scene::SkinnedModel> model = model::loadGltfModel(models + file);
    ASSERT_TRUE(model) << model.error();
    const scene::SkinnedRuntime r = runtimeOf(*model);
    const SkinningShader s = load("skin4_dx9.vsh");
    const float duration = r.animations.at(0).duration;
    for (int k = 0; k < 5; ++k) {
      const float t = duration * static_cast<float>(k) / 4.0f;
      const Check c = compareWithReference(s, r, size_t{0}, t);
      EXPECT_LE(c.maxError, 1e-5 * c.diagonal) << file << " at " << t;
    }
  }
}

}  // namespace
}  // namespace skinview::vsskin

namespace skinview::vsskin {
namespace {

// A shader with the DirectX 8 SDK's constant layout (world-view palette of 4
// registers per bone, projection alone, view-space light; described by a
// sidecar file, not annotations) is driven correctly: with identity view and
// projection its oPos is the reference position, and with a real camera it
// is projection * view * the reference position.
TEST(InterpreterSkinning, SdkLayoutShaderDrivenThroughItsBindingFile) {
  const std::string data = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vsskin/data/";
  Result<SkinningShader> s = loadSkinningShader(data + "sdk_style_skin4.vsh", data + "sdk_style_skin4.binding");
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->interface.paletteSpace, PaletteSpace::View);
  EXPECT_EQ(s->bonesPerBatch(), 21u);  // (96 - 9) / 4
  const scene::SkinnedRuntime arm = runtimeOf(scene::makeArmModel());
  const Check identity = compareWithReference(*s, arm, size_t{0}, 1.7f);
  EXPECT_LE(identity.maxError, 1e-5 * identity.diagonal);

  auto mesh = prepareMesh(*s, arm);
  auto palette = scene::samplePalette(arm, size_t{0}, 1.7f);
  auto posed = scene::poseReference(arm, size_t{0}, 1.7f);
  ASSERT_TRUE(mesh && palette && posed);
  SceneConstants camera;
  camera.view = glm::lookAt(glm::vec3(0.5f, 0.8f, 3.0f), glm::vec3(0.2f, 0.3f, 0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspectiveRH_ZO(glm::radians(40.0f), 4.0f / 3.0f, 0.1f, 20.0f);
  const auto out = runShaderOnCpu(*s, *mesh, *palette, camera);
  double worst = 0.0;
  for (size_t v = 0; v < out.size(); ++v) {
    const glm::dvec4 want = glm::dmat4(camera.projection) * glm::dmat4(camera.view) *
                            glm::dvec4(glm::dvec3(posed->positions[mesh->batched.sourceVertex[v]]), 1.0);
    const glm::dvec4 got(out[v].pos.x, out[v].pos.y, out[v].pos.z, out[v].pos.w);
    worst = std::max(worst, glm::length(got - want) / std::max(1.0, std::abs(want.w)));
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace skinview::vsskin
