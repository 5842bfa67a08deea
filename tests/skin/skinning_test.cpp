#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/skin/skinning.hpp"
#include "engine/skin/skinning_kernels.hpp"
#include "tests/skin/skin_test_rig.hpp"

using namespace skinview::skin;
using skinview::Result;
using detail::Kernel;
using namespace skinview::skin::test;

namespace {

// The condition number (Frobenius) of vertex v's blended upper 3x3, in double.
// Normals under scale go through its inverse, so single precision can only
// promise them to about 1e-7 times this (measured: at most 9e-8 times it, for
// every kernel and for the scalar loop alike).
double blendedCondition(const Rig& r, const std::vector<glm::mat4>& palette, size_t v) {
  glm::dmat3 b(0.0);
  for (uint32_t i = 0; i < r.influences; ++i) {
    const size_t k = v * r.influences + i;
    b += static_cast<double>(r.weights[k]) * glm::dmat3(glm::dmat4(palette[r.joints[k]]));
  }
  const auto norm = [](const glm::dmat3& m) { return std::sqrt(glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2])); };
  return norm(b) * norm(glm::inverse(b));
}

}  // namespace

TEST(Skinning, IdentityPaletteReproducesTheInput) {
  std::mt19937 rng(7);
  Rig r = randomRig(rng, 100, 4, 5);
  std::vector<glm::mat4> palette(5, glm::mat4(1.0f));
  std::vector<glm::vec3> p(100), n(100);
  ASSERT_TRUE(skinReference(r.input(), palette, false, {p, n}));
  for (size_t v = 0; v < 100; ++v) {
    EXPECT_NEAR(glm::length(p[v] - r.positions[v]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(n[v] - r.normals[v]), 0.0f, 1e-6f);
  }
}

TEST(Skinning, ARigidVertexFollowsItsBoneExactly) {
  Rig r;
  r.influences = 1;
  r.positions = {{1.0f, 2.0f, 3.0f}};
  r.normals = {{0.0f, 0.0f, 1.0f}};
  r.joints = {1};
  r.weights = {1.0f};
  std::vector<glm::mat4> palette = {glm::mat4(1.0f), glm::rotate(glm::translate(glm::mat4(1.0f), {5, 0, 0}), glm::radians(90.0f), {1, 0, 0})};
  std::vector<glm::vec3> p(1), n(1);
  for (auto run : {skinReference, skinFast}) {
    ASSERT_TRUE(run(r.input(), palette, false, {p, n}));
    const glm::vec3 expected = glm::vec3(palette[1] * glm::vec4(1, 2, 3, 1));
    EXPECT_NEAR(glm::length(p[0] - expected), 0.0f, 1e-6f);
    EXPECT_NEAR(n[0].y, -1.0f, 1e-6f);  // +z rotated 90 degrees about x
  }
}

TEST(Skinning, AnElbowVertexHalfwayBetweenTwoBonesAtNinetyDegrees) {
  // Upper arm along +x from the origin to the elbow at (1,0,0); the forearm
  // turns 90 degrees about z at the elbow. A vertex on the elbow's surface at
  // (1, r, 0) weighted 0.5/0.5: the upper arm keeps it at (1, r, 0); the
  // forearm takes it to (1 - r, 0, 0) (rotating (0, r) by 90 degrees about the
  // elbow). The blend is the midpoint (1 - r/2, r/2, 0).
  const float r = 0.2f;
  glm::mat4 forearm = glm::translate(glm::mat4(1.0f), {1, 0, 0}) * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}) *
                      glm::translate(glm::mat4(1.0f), {-1, 0, 0});
  std::vector<glm::mat4> palette = {glm::mat4(1.0f), forearm};
  Rig v;
  v.influences = 2;
  v.positions = {{1.0f, r, 0.0f}};
  v.joints = {0, 1};
  v.weights = {0.5f, 0.5f};
  std::vector<glm::vec3> p(1), none;
  for (auto run : {skinReference, skinFast}) {
    ASSERT_TRUE(run(v.input(), palette, false, {p, none}));
    EXPECT_NEAR(p[0].x, 1.0f - r / 2.0f, 1e-6f);
    EXPECT_NEAR(p[0].y, r / 2.0f, 1e-6f);
    EXPECT_NEAR(p[0].z, 0.0f, 1e-6f);
  }
}

TEST(Skinning, FastPathEqualsTheDoubleReferenceOnRandomRigs) {
  std::mt19937 rng(42);
  for (uint32_t influences : {1u, 2u, 3u, 4u, 6u}) {
    for (bool scale : {false, true}) {
      Rig r = randomRig(rng, 2000, influences, 40);
      std::vector<glm::mat4> palette = randomPalette(rng, 40, scale);
      ASSERT_EQ(paletteHasScale(palette), scale);
      std::vector<glm::vec3> pr(2000), nr(2000), pf(2000), nf(2000);
      ASSERT_TRUE(skinReference(r.input(), palette, scale, {pr, nr}));
      ASSERT_TRUE(skinFast(r.input(), palette, scale, {pf, nf}));
      const float size = 4.0f;  // the rig spans about [-2, 2]
      for (size_t v = 0; v < pr.size(); ++v) {
        ASSERT_LT(glm::length(pf[v] - pr[v]), 1e-5f * size) << "vertex " << v << " influences " << influences;
        ASSERT_LT(glm::length(nf[v] - nr[v]), 1e-5f) << "normal " << v;
      }
    }
  }
}

TEST(Skinning, NormalsUseTheInverseTransposeUnderScale) {
  // Scale x by 4: a surface x + y = 0 becomes 4x' ... its normal (1,1,0)/sqrt2
  // must become proportional to (1/4, 1, 0), not (4, 1, 0).
  std::vector<glm::mat4> palette = {glm::scale(glm::mat4(1.0f), {4.0f, 1.0f, 1.0f})};
  Rig r;
  r.influences = 1;
  r.positions = {{0, 0, 0}};
  r.normals = {glm::normalize(glm::vec3(1, 1, 0))};
  r.joints = {0};
  r.weights = {1.0f};
  std::vector<glm::vec3> p(1), n(1);
  ASSERT_TRUE(paletteHasScale(palette));
  ASSERT_TRUE(skinReference(r.input(), palette, true, {p, n}));
  const glm::vec3 expected = glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f));
  EXPECT_NEAR(glm::length(n[0] - expected), 0.0f, 1e-6f);
}

TEST(SkinningValidation, BadInfluencesAreNamed) {
  Rig r;
  r.influences = 2;
  r.positions = {{0, 0, 0}, {1, 0, 0}};
  r.joints = {0, 1, 0, 9};
  r.weights = {0.5f, 0.5f, 0.5f, 0.5f};
  Result<void> range = validateInfluences(r.input(), 2);
  ASSERT_FALSE(range);
  EXPECT_NE(range.error().find("vertex 1, influence 1: joint index 9 is out of range"), std::string::npos)
      << range.error();
  r.joints = {0, 1, 0, 1};
  r.weights[2] = std::nanf("");
  Result<void> nan = validateInfluences(r.input(), 2);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().find("vertex 1, influence 0: the weight is not a finite number"), std::string::npos);
  r.weights[2] = -0.25f;
  Result<void> negative = validateInfluences(r.input(), 2);
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().find("is negative"), std::string::npos);
  r.weights[2] = 0.5f;
  EXPECT_TRUE(validateInfluences(r.input(), 2));
}

TEST(SkinningValidation, SizeMismatchesAreRefusedNotRead) {
  Rig r;
  r.influences = 4;
  r.positions = {{0, 0, 0}};
  r.joints = {0, 0, 0};
  r.weights = {1, 0, 0};
  std::vector<glm::vec3> p(1), none;
  std::vector<glm::mat4> palette(1, glm::mat4(1.0f));
  EXPECT_FALSE(skinFast(r.input(), palette, false, {p, none}));
  EXPECT_FALSE(skinReference(r.input(), palette, false, {p, none}));
  r.joints = {0, 0, 0, 0};
  r.weights = {1, 0, 0, 0};
  std::vector<glm::vec3> tooSmall;
  EXPECT_FALSE(skinFast(r.input(), palette, false, {tooSmall, none}));
  EXPECT_FALSE(skinFast(r.input(), {}, false, {p, none}));
}

// ---- The kernels behind skinFast, each forced in turn ----------------------

TEST(SkinningKernels, TheBestKernelIsSupportedAndTheScalarOneAlwaysIs) {
  EXPECT_TRUE(detail::kernelSupported(Kernel::Scalar));
  EXPECT_TRUE(detail::kernelSupported(detail::bestKernel()));
#if defined(SKINVIEW_SKIN_X86)
  EXPECT_TRUE(detail::kernelSupported(Kernel::Sse2));
#endif
  for (Kernel k : {Kernel::Scalar, Kernel::Sse2, Kernel::Avx2, Kernel::Avx512}) {
    std::printf("[ kernel   ] %-7s %s\n", detail::kernelName(k), detail::kernelSupported(k) ? "supported" : "not supported");
  }
}

TEST(SkinningKernels, AnUnsupportedKernelIsAnErrorNotACrash) {
  Rig r;
  r.influences = 1;
  r.positions = {{1, 2, 3}};
  r.joints = {0};
  r.weights = {1};
  std::vector<glm::mat4> palette(1, glm::mat4(1.0f));
  std::vector<glm::vec3> p(1), none;
  for (Kernel k : {Kernel::Scalar, Kernel::Sse2, Kernel::Avx2, Kernel::Avx512}) {
    EXPECT_EQ(static_cast<bool>(detail::skinFastWith(k, r.input(), palette, false, {p, none})), detail::kernelSupported(k))
        << detail::kernelName(k);
  }
}

// Every kernel against the double reference: 1 to 6 influences, vertex counts
// around the group size of 4 and the prefetch distance, rotation-only and
// scaled palettes, with and without normals.
TEST(SkinningKernels, EveryKernelEqualsTheDoubleReference) {
  std::mt19937 rng(2024);
  const float size = 4.0f;  // the rig spans about [-2, 2]
  for (Kernel kernel : supportedKernels()) {
    for (uint32_t influences : {1u, 2u, 3u, 4u, 5u, 6u}) {
      for (size_t vertices : {size_t{1}, size_t{2}, size_t{3}, size_t{4}, size_t{5}, size_t{7}, size_t{8}, size_t{9},
                              size_t{131}, size_t{132}, size_t{133}, size_t{1003}}) {
        for (bool scale : {false, true}) {
          Rig r = randomRig(rng, vertices, influences, 40);
          std::vector<glm::mat4> palette = randomPalette(rng, 40, scale);
          ASSERT_EQ(paletteHasScale(palette), scale);
          std::vector<glm::vec3> pr(vertices), nr(vertices), pf(vertices), nf(vertices), pOnly(vertices), none;
          ASSERT_TRUE(skinReference(r.input(), palette, scale, {pr, nr}));
          ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, scale, {pf, nf}));
          SkinningInput withoutNormals = r.input();
          withoutNormals.normals = {};
          ASSERT_TRUE(detail::skinFastWith(kernel, withoutNormals, palette, scale, {pOnly, none}));
          for (size_t v = 0; v < vertices; ++v) {
            const auto where = [&] {
              return ::testing::Message() << detail::kernelName(kernel) << ": vertex " << v << " of " << vertices << ", "
                                          << influences << " influences, scale " << scale;
            };
            ASSERT_LT(glm::length(pf[v] - pr[v]), 1e-5f * size) << where();
            const double normalTolerance = scale ? std::max(1e-5, 2e-7 * blendedCondition(r, palette, v)) : 1e-5;
            ASSERT_LT(glm::length(nf[v] - nr[v]), normalTolerance) << where() << " (normal)";
            ASSERT_EQ(pOnly[v], pf[v]) << where() << ": positions differ without normals";
          }
        }
      }
    }
  }
}

// The SIMD kernels agree with the scalar one to a few float ulps (they differ
// in fused multiply-adds and summation order only), tighter than the reference
// test; normals under scale within twice the bound of blendedCondition (the
// errors of two kernels need not be on the same side).
TEST(SkinningKernels, TheSimdKernelsAgreeWithTheScalarOne) {
  std::mt19937 rng(77);
  for (bool scale : {false, true}) {
    for (uint32_t influences : {1u, 3u, 4u, 6u}) {
      Rig r = randomRig(rng, 4099, influences, 100);
      std::vector<glm::mat4> palette = randomPalette(rng, 100, scale);
      std::vector<glm::vec3> ps(4099), ns(4099);
      ASSERT_TRUE(detail::skinFastWith(Kernel::Scalar, r.input(), palette, scale, {ps, ns}));
      for (Kernel kernel : supportedKernels()) {
        std::vector<glm::vec3> pk(4099), nk(4099);
        ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, scale, {pk, nk}));
        for (size_t v = 0; v < ps.size(); ++v) {
          ASSERT_LT(glm::length(pk[v] - ps[v]), 1e-6f) << detail::kernelName(kernel) << " vertex " << v;
          const double normalTolerance = scale ? std::max(1e-6, 4e-7 * blendedCondition(r, palette, v)) : 1e-6;
          ASSERT_LT(glm::length(nk[v] - ns[v]), normalTolerance) << detail::kernelName(kernel) << " normal " << v;
        }
      }
    }
  }
}

// Kernels work on groups of four vertices; the last partial group must give
// every vertex exactly the result it gets inside a full group.
TEST(SkinningKernels, AVertexResultDoesNotDependOnItsPlaceInTheMesh) {
  std::mt19937 rng(5);
  Rig r = randomRig(rng, 11, 4, 20);
  std::vector<glm::mat4> palette = randomPalette(rng, 20, true);
  for (Kernel kernel : supportedKernels()) {
    for (bool scale : {false, true}) {
      std::vector<glm::vec3> p(11), n(11);
      ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, scale, {p, n}));
      for (size_t first = 1; first < 11; ++first) {
        const size_t count = 11 - first;
        SkinningInput part{4, std::span(r.joints).subspan(4 * first), std::span(r.weights).subspan(4 * first),
                           std::span(r.positions).subspan(first), std::span(r.normals).subspan(first)};
        std::vector<glm::vec3> pp(count), np(count);
        ASSERT_TRUE(detail::skinFastWith(kernel, part, palette, scale, {pp, np}));
        for (size_t v = 0; v < count; ++v) {
          ASSERT_EQ(pp[v], p[first + v]) << detail::kernelName(kernel) << " from " << first << " vertex " << v;
          ASSERT_EQ(np[v], n[first + v]) << detail::kernelName(kernel) << " from " << first << " normal " << v;
        }
      }
    }
  }
}

TEST(SkinningKernels, SkinningInPlaceEqualsSkinningIntoOtherArrays) {
  std::mt19937 rng(9);
  for (Kernel kernel : supportedKernels()) {
    Rig r = randomRig(rng, 1001, 4, 30);
    std::vector<glm::mat4> palette = randomPalette(rng, 30, false);
    std::vector<glm::vec3> p(r.positions.size()), n(r.normals.size());
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, false, {p, n}));
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, false, {r.positions, r.normals}));
    EXPECT_EQ(r.positions, p) << detail::kernelName(kernel);
    EXPECT_EQ(r.normals, n) << detail::kernelName(kernel);
  }
}

// Interleaved outputs (a strided StridedVec3, as a mapped vertex buffer of
// 48-byte vertices is) get the same bits as packed arrays, every kernel, every
// influence count, with and without scale, and the bytes between the fields
// are left alone.
TEST(SkinningKernels, StridedOutputsEqualPackedOutputsBitForBit) {
  struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    float other[6];
  };
  static_assert(sizeof(Vertex) == 48);
  std::mt19937 rng(21);
  for (Kernel kernel : supportedKernels()) {
    for (uint32_t influences : {1u, 2u, 3u, 4u, 6u}) {
      for (bool scale : {false, true}) {
        Rig r = randomRig(rng, 1003, influences, 40);
        std::vector<glm::mat4> palette = randomPalette(rng, 40, scale);
        std::vector<glm::vec3> p(r.positions.size()), n(r.normals.size());
        ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, scale, {p, n}));
        std::vector<Vertex> vertices(r.positions.size());
        for (Vertex& v : vertices) std::fill(std::begin(v.other), std::end(v.other), 7.0f);
        const SkinningOutput strided{StridedVec3(&vertices[0].position.x, vertices.size(), sizeof(Vertex)),
                                     StridedVec3(&vertices[0].normal.x, vertices.size(), sizeof(Vertex))};
        ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, scale, strided));
        for (size_t v = 0; v < vertices.size(); ++v) {
          ASSERT_EQ(std::memcmp(&vertices[v].position, &p[v], sizeof(glm::vec3)), 0)
              << detail::kernelName(kernel) << " influences " << influences << " vertex " << v;
          ASSERT_EQ(std::memcmp(&vertices[v].normal, &n[v], sizeof(glm::vec3)), 0)
              << detail::kernelName(kernel) << " influences " << influences << " vertex " << v;
          for (float f : vertices[v].other) ASSERT_EQ(f, 7.0f) << "vertex " << v << " written past its fields";
        }
      }
    }
  }
  // The reference skinner writes strided outputs too.
  Rig r = randomRig(rng, 17, 4, 5);
  std::vector<glm::mat4> palette = randomPalette(rng, 5, false);
  std::vector<glm::vec3> p(r.positions.size()), n(r.normals.size());
  ASSERT_TRUE(skinReference(r.input(), palette, false, {p, n}));
  std::vector<Vertex> vertices(r.positions.size());
  ASSERT_TRUE(skinReference(r.input(), palette, false,
                            {StridedVec3(&vertices[0].position.x, vertices.size(), sizeof(Vertex)),
                             StridedVec3(&vertices[0].normal.x, vertices.size(), sizeof(Vertex))}));
  for (size_t v = 0; v < vertices.size(); ++v) EXPECT_EQ(vertices[v].position, p[v]);
}

TEST(SkinningValidation, AStrideShorterThanAVectorOrNotOfWholeFloatsIsRefused) {
  std::mt19937 rng(22);
  Rig r = randomRig(rng, 8, 4, 3);
  std::vector<glm::mat4> palette = randomPalette(rng, 3, false);
  std::vector<float> space(8 * 16);
  for (size_t stride : {size_t{8}, size_t{13}}) {
    const SkinningOutput out{StridedVec3(space.data(), 8, stride), StridedVec3(space.data(), 8, 16)};
    const Result<void> skinned = skinFast(r.input(), palette, false, out);
    ASSERT_FALSE(skinned) << stride;
    EXPECT_NE(skinned.error().find("stride"), std::string::npos) << skinned.error();
  }
}

// The kernels copy a palette that is not 64-byte aligned (when the mesh is
// large enough for it to pay; always, for SSE2, one not 16-byte aligned): the
// results must not depend on it.
TEST(SkinningKernels, ThePaletteAlignmentDoesNotChangeTheResult) {
  std::mt19937 rng(11);
  const std::vector<glm::mat4> palette = randomPalette(rng, 16, true);
  std::vector<glm::mat4> storage(palette.size() + 1);
  ASSERT_EQ(reinterpret_cast<uintptr_t>(storage.data()) % 16, 0u);
  for (Kernel kernel : supportedKernels()) {
    for (size_t vertices : {size_t{10}, size_t{200}}) {  // below and above the copying threshold
      Rig r = randomRig(rng, vertices, 4, 16);
      std::vector<glm::vec3> p0(vertices), n0(vertices);
      for (size_t offset : {size_t{0}, size_t{1}, size_t{4}, size_t{8}, size_t{12}}) {  // in floats: 4, 16, 32 and 48 bytes off the first
        float* base = &storage[0][0][0] + offset;
        std::memcpy(base, palette.data(), palette.size() * sizeof(glm::mat4));
        // A view of the shifted floats as matrices (glm::mat4 is 16 floats, aligned as a float).
        std::span<const glm::mat4> shifted(reinterpret_cast<const glm::mat4*>(static_cast<const void*>(base)), palette.size());
        std::vector<glm::vec3> p(vertices), n(vertices);
        ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), shifted, true, {p, n}));
        if (offset == 0) {
          p0 = p;
          n0 = n;
        } else {
          EXPECT_EQ(p, p0) << detail::kernelName(kernel) << " offset " << offset;
          EXPECT_EQ(n, n0) << detail::kernelName(kernel) << " offset " << offset;
        }
      }
    }
  }
}

TEST(SkinningKernels, ZeroWeightsGiveTheOriginAndAZeroNormal) {
  // `len > 0 ? v / len : v`: a zero normal stays zero (no NaN).
  Rig r;
  r.influences = 4;
  for (int v = 0; v < 6; ++v) {
    r.positions.push_back({1.0f + static_cast<float>(v), 2, 3});
    r.normals.push_back({0, 0, 1});
    for (int i = 0; i < 4; ++i) {
      r.joints.push_back(static_cast<uint16_t>(i));
      r.weights.push_back(v == 2 ? 0.0f : 0.25f);
    }
  }
  std::vector<glm::mat4> palette(4, glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0, 1, 0)));
  for (Kernel kernel : supportedKernels()) {
    std::vector<glm::vec3> p(6), n(6);
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, false, {p, n}));
    EXPECT_EQ(p[2], glm::vec3(0.0f)) << detail::kernelName(kernel);
    EXPECT_EQ(n[2], glm::vec3(0.0f)) << detail::kernelName(kernel);
    EXPECT_NEAR(glm::length(n[3]), 1.0f, 1e-6f) << detail::kernelName(kernel);
  }
}

TEST(SkinningKernels, AMirroringPaletteFlipsNormalsLikeTheReference) {
  // A negative determinant: the inverse transpose keeps its sign through the
  // normalisation (the normal of a mirrored surface points the other way).
  std::mt19937 rng(13);
  std::vector<glm::mat4> palette = randomPalette(rng, 8, true);
  for (glm::mat4& m : palette) m = glm::scale(m, glm::vec3(-1.0f, 1.0f, 1.0f));
  ASSERT_TRUE(paletteHasScale(palette));
  Rig r = randomRig(rng, 37, 1, 8);  // one influence: the blend of mirrors stays well conditioned
  std::vector<glm::vec3> pr(37), nr(37);
  ASSERT_TRUE(skinReference(r.input(), palette, true, {pr, nr}));
  for (Kernel kernel : supportedKernels()) {
    std::vector<glm::vec3> p(37), n(37);
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, true, {p, n}));
    for (size_t v = 0; v < 37; ++v) ASSERT_LT(glm::length(n[v] - nr[v]), 1e-5f) << detail::kernelName(kernel) << " normal " << v;
  }
}
