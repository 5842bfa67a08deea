// InterpolationTest.gltf: nine animations, one channel each, covering STEP,
// LINEAR and CUBICSPLINE on translation, rotation and scale. Each is sampled
// (sampleAnimation on the runtime built by buildSkinnedRuntime) before its
// first key, at every key, between keys and after the last, and compared with
// the glTF 2.0 formulas (Appendix C) evaluated here on the raw key values read
// from interpolation_test.bin by the test's own accessor reader.
//
// What the file holds (python3 on the JSON and the .bin):
//   animation              node       path         sampler       keys
//   0 "Step Scale"         Cube       scale        STEP          5 (t 0.0417 .. 1.6667)
//   1 "Linear Scale"       Cube.001   scale        CUBICSPLINE   5 (zero tangents)
//   2 "CubicSpline Scale"  Cube.002   scale        CUBICSPLINE   5 (zero tangents)
//   3 "Step Rotation"      Cube.003   rotation     STEP          5 (t 0 .. 1.7083)
//   4 "CubicSpline Rot."   Cube.004   rotation     CUBICSPLINE   5 (non-zero tangents)
//   5 "Linear Rotation"    Cube.005   rotation     LINEAR        5
//   6 "Step Translation"   Cube.006   translation  STEP          5
//   7 "CubicSpline Transl" Cube.008   translation  CUBICSPLINE   5 (zero tangents)
//   8 "Linear Translation" Cube.009   translation  LINEAR        5
// (animation 1 is named "Linear Scale" but its sampler is CUBICSPLINE: the
// test follows the sampler.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/anim/animation.hpp"
#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::model {
namespace {

using namespace skinview::testing::gltf;  // NOLINT: test helpers

const std::filesystem::path kFile = kModels / "InterpolationTest/InterpolationTest.gltf";

struct RawChannel {
  std::string animation;
  std::string node;
  std::string path;           // translation, rotation or scale
  std::string interpolation;  // STEP, LINEAR or CUBICSPLINE
  size_t width = 3;           // 3, or 4 for rotations
  std::vector<double> times;
  std::vector<double> values;  // width per entry; three entries per key for CUBICSPLINE

  bool cubic() const { return interpolation == "CUBICSPLINE"; }
  // Entry e (in-tangent, value or out-tangent for CUBICSPLINE).
  std::vector<double> entry(size_t e) const {
    return {values.begin() + static_cast<std::ptrdiff_t>(e * width),
            values.begin() + static_cast<std::ptrdiff_t>((e + 1) * width)};
  }
  std::vector<double> value(size_t k) const { return entry(cubic() ? 3 * k + 1 : k); }
};

std::vector<RawChannel> readChannels() {
  const Document doc = readDocument(kFile);
  std::vector<RawChannel> out;
  for (const Json& a : doc.json["animations"]) {
    for (const Json& c : a["channels"]) {
      const Json& s = a["samplers"][c["sampler"].get<size_t>()];
      RawChannel r;
      r.animation = a.value("name", std::string());
      r.node = nodeName(doc.json, c["target"]["node"].get<size_t>());
      r.path = c["target"]["path"].get<std::string>();
      r.interpolation = s.value("interpolation", std::string("LINEAR"));
      r.width = r.path == "rotation" ? 4 : 3;
      r.times = readAccessor(doc, s["input"].get<size_t>());
      r.values = readAccessor(doc, s["output"].get<size_t>());
      out.push_back(r);
    }
  }
  return out;
}

std::vector<double> normalizedVec(std::vector<double> v) {
  double n = 0.0;
  for (double x : v) n += x * x;
  n = std::sqrt(n);
  for (double& x : v) x /= n;
  return v;
}

// The glTF 2.0 sampler at time t (Appendix C). Before the first key and after
// the last the end key's value holds. Rotations come out normalised.
std::vector<double> specSample(const RawChannel& c, double t) {
  const size_t n = c.times.size();
  const bool rotation = c.width == 4;
  auto finish = [&](std::vector<double> v) { return rotation ? normalizedVec(std::move(v)) : v; };
  if (t <= c.times.front()) return finish(c.value(0));
  if (t >= c.times.back()) return finish(c.value(n - 1));
  size_t k = 0;
  while (k + 1 < n && c.times[k + 1] <= t) ++k;
  const double td = c.times[k + 1] - c.times[k];
  const double s = (t - c.times[k]) / td;
  if (c.interpolation == "STEP") return finish(c.value(k));
  if (c.interpolation == "LINEAR") {
    const std::vector<double> a = c.value(k);
    const std::vector<double> b = c.value(k + 1);
    if (rotation) {
      const DQuat q = slerpSpec(normalized({a[0], a[1], a[2], a[3]}), normalized({b[0], b[1], b[2], b[3]}), s);
      return {q.x, q.y, q.z, q.w};
    }
    return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
  }
  // CUBICSPLINE: p(s) = (2s^3 - 3s^2 + 1) v_k + td (s^3 - 2s^2 + s) b_k
  //                   + (-2s^3 + 3s^2) v_k+1 + td (s^3 - s^2) a_k+1,
  // b_k the out-tangent of key k, a_k+1 the in-tangent of key k + 1.
  const std::vector<double> vk = c.entry(3 * k + 1);
  const std::vector<double> bk = c.entry(3 * k + 2);
  const std::vector<double> ak1 = c.entry(3 * (k + 1));
  const std::vector<double> vk1 = c.entry(3 * (k + 1) + 1);
  const double s2 = s * s;
  const double s3 = s2 * s;
  std::vector<double> p(c.width);
  for (size_t i = 0; i < c.width; ++i) {
    p[i] = (2 * s3 - 3 * s2 + 1) * vk[i] + td * (s3 - 2 * s2 + s) * bk[i] + (-2 * s3 + 3 * s2) * vk1[i] +
           td * (s3 - s2) * ak1[i];
  }
  return finish(p);
}

// Times to sample a channel at: before the first key, every key, points
// inside every interval (a quarter, the middle, just before the next key),
// the last key and after it. Deliberately not in order, so the sampling
// cursor has to go back.
std::vector<float> sampleTimes(const RawChannel& c) {
  std::vector<float> ts;
  for (size_t k = 0; k < c.times.size(); ++k) {
    const float tk = static_cast<float>(c.times[k]);
    ts.push_back(tk);
    if (k + 1 < c.times.size()) {
      const double td = c.times[k + 1] - c.times[k];
      for (double f : {0.25, 0.5, 0.9}) ts.push_back(static_cast<float>(c.times[k] + f * td));
      ts.push_back(static_cast<float>(c.times[k + 1] - 1e-3));
    }
  }
  ts.push_back(static_cast<float>(c.times.back()) + 1.0f);
  ts.push_back(static_cast<float>(c.times.front()) - 0.5f);
  std::vector<float> shuffled;
  for (size_t i = 0; i < ts.size(); i += 2) shuffled.push_back(ts[i]);
  for (size_t i = 1; i < ts.size(); i += 2) shuffled.push_back(ts[i]);
  return shuffled;
}

std::vector<double> channelOf(const anim::Transform& x, const std::string& path) {
  if (path == "translation") return {x.translation.x, x.translation.y, x.translation.z};
  if (path == "scale") return {x.scale.x, x.scale.y, x.scale.z};
  return {x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w};
}

double distance(const std::vector<double>& got, const std::vector<double>& want, bool rotation) {
  double same = 0.0, opposite = 0.0;
  for (size_t i = 0; i < want.size(); ++i) {
    same = std::max(same, std::fabs(got[i] - want[i]));
    opposite = std::max(opposite, std::fabs(got[i] + want[i]));
  }
  return rotation ? std::min(same, opposite) : same;  // q and -q are one rotation
}

std::string show(const std::vector<double>& v) {
  std::string s = "(";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + ")";
}

class GltfInterpolation : public ::testing::Test {
 protected:
  // No assertions here: a failure in SetUpTestSuite makes GoogleTest report
  // the tests as skipped, which CTest does not count as failed. SetUp fails
  // each test instead, with the reason.
  static void SetUpTestSuite() {
    Result<scene::SkinnedModel> loaded = loadGltfModel(kFile);
    if (!loaded) {
      loadError_ = loaded.error();
      return;
    }
    Result<scene::SkinnedRuntime> built = scene::buildSkinnedRuntime(*loaded);
    if (!built) {
      loadError_ = built.error();
      return;
    }
    model_ = new scene::SkinnedModel(std::move(*loaded));
    runtime_ = new scene::SkinnedRuntime(std::move(*built));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete runtime_;
    model_ = nullptr;
    runtime_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(runtime_, nullptr) << loadError_; }

  // The local pose of animation `index` at `t`.
  static std::vector<anim::Transform> sample(size_t index, float t, anim::SamplingCache& cache) {
    std::vector<anim::Transform> local(runtime_->skeleton.boneCount());
    Result<void> ok = anim::sampleAnimation(runtime_->animations[index], runtime_->skeleton, t, cache, local);
    EXPECT_TRUE(ok) << ok.error();
    return local;
  }

  static inline scene::SkinnedModel* model_ = nullptr;
  static inline scene::SkinnedRuntime* runtime_ = nullptr;
  static inline std::string loadError_;
};

TEST_F(GltfInterpolation, TheFileHasTheChannelsTheTestExpects) {
  const std::vector<RawChannel> channels = readChannels();
  ASSERT_EQ(channels.size(), 9u);
  ASSERT_EQ(runtime_->animations.size(), 9u);
  size_t step = 0, linear = 0, cubic = 0;
  for (const RawChannel& c : channels) {
    ASSERT_EQ(c.times.size(), 5u) << c.animation;
    ASSERT_EQ(c.values.size(), c.width * (c.cubic() ? 15u : 5u)) << c.animation;
    step += c.interpolation == "STEP";
    linear += c.interpolation == "LINEAR";
    cubic += c.cubic();
  }
  EXPECT_EQ(step, 3u);
  EXPECT_EQ(linear, 2u);
  EXPECT_EQ(cubic, 4u);
}

TEST_F(GltfInterpolation, EachAnimationSamplesAsTheSpecificationSays) {
  const std::vector<RawChannel> channels = readChannels();
  ASSERT_EQ(channels.size(), runtime_->animations.size());
  for (size_t a = 0; a < channels.size(); ++a) {
    const RawChannel& c = channels[a];
    SCOPED_TRACE("animation " + std::to_string(a) + " \"" + c.animation + "\" (" + c.node + " " + c.path + ", " +
                 c.interpolation + ")");
    const anim::Animation& animation = runtime_->animations[a];
    EXPECT_EQ(animation.name, c.animation);
    const std::optional<uint32_t> bone = runtime_->skeleton.findBone(c.node);
    ASSERT_TRUE(bone) << "no bone " << c.node;

    // The runtime track keeps the sampler's interpolation and keys.
    const auto track = std::find_if(animation.tracks.begin(), animation.tracks.end(),
                                    [&](const anim::Track& t) { return t.bone == *bone; });
    ASSERT_NE(track, animation.tracks.end());
    const anim::Interpolation wanted = c.interpolation == "STEP"     ? anim::Interpolation::Step
                                       : c.interpolation == "LINEAR" ? anim::Interpolation::Linear
                                                                     : anim::Interpolation::CubicSpline;
    size_t keys = 0;
    if (c.path == "translation") {
      EXPECT_EQ(track->translation.interpolation, wanted);
      keys = track->translation.keyCount();
    } else if (c.path == "rotation") {
      EXPECT_EQ(track->rotation.interpolation, wanted);
      keys = track->rotation.keyCount();
    } else {
      EXPECT_EQ(track->scale.interpolation, wanted);
      keys = track->scale.keyCount();
    }
    EXPECT_EQ(keys, c.times.size());

    anim::SamplingCache cache;
    for (float t : sampleTimes(c)) {
      const std::vector<anim::Transform> local = sample(a, t, cache);
      ASSERT_EQ(local.size(), runtime_->skeleton.boneCount());
      const std::vector<double> want = specSample(c, double{t});
      const std::vector<double> got = channelOf(local[*bone], c.path);
      EXPECT_LT(distance(got, want, c.width == 4), 1e-5)
          << "t " << t << ": got " << show(got) << ", expected " << show(want);
      // The other two channels of the node keep its bind pose.
      const anim::Transform& bind = runtime_->skeleton.bindPose[*bone];
      for (const char* other : {"translation", "rotation", "scale"}) {
        if (c.path == other) continue;
        const bool rotation = std::string(other) == "rotation";
        EXPECT_LT(distance(channelOf(local[*bone], other), channelOf(bind, other), rotation), 1e-6)
            << other << " at t " << t;
      }
    }
  }
}

// Spot checks with the numbers written out, so that the evaluator above is
// itself checked against values worked out by hand.
TEST_F(GltfInterpolation, HandWorkedValues) {
  anim::SamplingCache cache;
  auto at = [&](size_t animation, const char* node, float t) {
    const std::optional<uint32_t> bone = runtime_->skeleton.findBone(node);
    EXPECT_TRUE(bone) << node;
    return bone ? sample(animation, t, cache)[*bone] : anim::Transform{};
  };
  // 6 "Step Translation", Cube.006: keys t = 0, 0.4583, 0.8333, 1.2917, 1.7083,
  // y = 6.6652, 10, 6, 10, 6. STEP holds the previous key: y(0.6) = 10,
  // y(0.8333 - 0.01) = 10, y(1.0) = 6, y(0.2) = 6.665226.
  EXPECT_NEAR(at(6, "Cube.006", 0.6f).translation.y, 10.0, 1e-6);
  EXPECT_NEAR(at(6, "Cube.006", 0.8233f).translation.y, 10.0, 1e-6);
  EXPECT_NEAR(at(6, "Cube.006", 1.0f).translation.y, 6.0, 1e-6);
  EXPECT_NEAR(at(6, "Cube.006", 0.2f).translation.y, 6.665226459503174, 1e-6);
  // 8 "Linear Translation", Cube.009: keys t = 0, 0.41667 with y = 6.621015, 10:
  // halfway (t = 0.208333) y = (6.621015 + 10) / 2 = 8.3105073.
  EXPECT_NEAR(at(8, "Cube.009", 0.4166666567325592f / 2.0f).translation.y, (6.621014595031738 + 10.0) / 2.0, 1e-5);
  // 2 "CubicSpline Scale", Cube.002: zero tangents, values 1 then 0.5 between
  // t = 0.041667 and 0.416667: at the middle the Hermite weights are 1/2 and 1/2:
  // 0.75; at a quarter (s = 0.25): h00 = 2/64 - 3/16 + 1 = 0.84375, so
  // 0.84375 + 0.15625 * 0.5 = 0.921875.
  const float t0 = 0.0416666679084301f, t1 = 0.4166666567325592f;
  EXPECT_NEAR(at(2, "Cube.002", (t0 + t1) / 2.0f).scale.x, 0.75, 1e-5);
  EXPECT_NEAR(at(2, "Cube.002", t0 + 0.25f * (t1 - t0)).scale.y, 0.921875, 1e-5);
  // 5 "Linear Rotation", Cube.005: identity to -45 degrees about z between
  // t = 0 and 0.41667: halfway, -22.5 degrees: (0, 0, -sin 11.25, cos 11.25).
  const glm::quat q = at(5, "Cube.005", t1 / 2.0f).rotation;
  const double half = 11.25 * 3.14159265358979323846 / 180.0;
  EXPECT_LT(quatDistance(q, DQuat{0.0, 0.0, -std::sin(half), std::cos(half)}), 1e-5);
  // 3 "Step Rotation", Cube.003: after the last key (t 1.7083) the last value,
  // (0, 0, -1, -4.37e-8): a half turn about z.
  EXPECT_LT(quatDistance(at(3, "Cube.003", 3.0f).rotation, DQuat{0.0, 0.0, -1.0, 0.0}), 1e-6);
  // 0 "Step Scale", Cube: before the first key (t 0.041667) the first value 1.
  EXPECT_NEAR(at(0, "Cube", 0.0f).scale.z, 1.0, 1e-6);
  EXPECT_NEAR(at(0, "Cube", 0.5f).scale.z, 0.5, 1e-6);
}

// sampleModelPose agrees: every animated node is a root, so its model matrix is
// its local transform (composed here explicitly from the spec's values).
TEST_F(GltfInterpolation, ModelPoseOfTheAnimatedNodes) {
  const std::vector<RawChannel> channels = readChannels();
  const Json json = readDocument(kFile).json;
  for (size_t a = 0; a < channels.size(); ++a) {
    const RawChannel& c = channels[a];
    const std::optional<uint32_t> bone = runtime_->skeleton.findBone(c.node);
    ASSERT_TRUE(bone) << c.node;
    size_t nodeIndex = 0;
    while (nodeName(json, nodeIndex) != c.node) ++nodeIndex;
    const Json& node = json["nodes"][nodeIndex];
    for (double f : {0.3, 0.7}) {
      const float t = static_cast<float>(c.times.front() + f * (c.times.back() - c.times.front()));
      Result<std::vector<glm::mat4>> pose = scene::sampleModelPose(*runtime_, a, t);
      ASSERT_TRUE(pose) << pose.error();
      Json animated = node;
      const std::vector<double> v = specSample(c, double{t});
      animated[c.path] = v;
      animated.erase("matrix");
      EXPECT_LT(maxDiff((*pose)[*bone], nodeMatrix(animated)), 1e-5) << c.animation << " at t " << t;
    }
  }
}

}  // namespace
}  // namespace skinview::model
