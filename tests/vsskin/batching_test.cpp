// Batching against the constant budget: every batch's bones fit, every
// triangle is drawn once with the same vertices and influences, and bad
// requests are refused with the vertex or triangle named.
#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/vsskin/batching.hpp"

namespace skinview::vsskin {
namespace {

scene::SkinnedRuntime runtimeOf(const scene::SkinnedModel& m) {
  Result<scene::SkinnedRuntime> r = scene::buildSkinnedRuntime(m);
  EXPECT_TRUE(r) << r.error();
  return std::move(r).value();
}

// Every batched triangle is the source triangle, in order, and each batched
// vertex carries its source's influences under batch-local names.
void expectFaithful(const scene::SkinnedRuntime& r, const BatchedMesh& b, uint32_t bonesPerBatch) {
  ASSERT_EQ(b.indices.size(), r.indices.size());
  size_t covered = 0;
  uint32_t owned = 0;  // batched vertices of the batches so far
  for (const SkinBatch& batch : b.batches) {
    EXPECT_LE(batch.paletteEntries.size(), bonesPerBatch);
    EXPECT_EQ(batch.firstIndex, covered);
    covered += batch.indexCount;
    // The batch's vertices follow the previous batch's, and its triangles use
    // each of them and no other (a capture draws the range as points).
    EXPECT_EQ(batch.firstVertex, owned);
    owned += batch.vertexCount;
    std::set<uint32_t> used;
    for (uint32_t i = batch.firstIndex; i < batch.firstIndex + batch.indexCount; ++i) used.insert(b.indices[i]);
    ASSERT_FALSE(used.empty());
    EXPECT_EQ(*used.begin(), batch.firstVertex);
    EXPECT_EQ(*used.rbegin(), batch.firstVertex + batch.vertexCount - 1);
    EXPECT_EQ(used.size(), batch.vertexCount);
    for (uint32_t i = batch.firstIndex; i < batch.firstIndex + batch.indexCount; ++i) {
      const uint32_t v = b.indices[i];
      ASSERT_EQ(b.sourceVertex[v], r.indices[i]) << "index " << i;
      // Weighted bones, mapped back to palette entries, equal the source's.
      std::multiset<std::pair<uint32_t, float>> got, want;
      for (uint32_t k = 0; k < b.influences; ++k) {
        const float w = b.weights[v * b.influences + k];
        if (w != 0.0f) got.insert({batch.paletteEntries.at(b.localJoints[v * b.influences + k]), w});
      }
      const uint32_t src = b.sourceVertex[v];
      for (uint32_t k = 0; k < r.influences; ++k) {
        const float w = r.weights[src * r.influences + k];
        if (w != 0.0f) want.insert({r.joints[src * r.influences + k], w});
      }
      EXPECT_EQ(got, want) << "vertex " << src;
    }
  }
  EXPECT_EQ(covered, r.indices.size());
  EXPECT_EQ(owned, b.vertexCount());
}

TEST(Batching, ChainRigSplitsUnder96ConstantsAndNotUnder256) {
  const scene::SkinnedRuntime r = runtimeOf(scene::makeChainRig(64));
  Result<BatchedMesh> small = buildBatches(r, 2, 29);
  ASSERT_TRUE(small) << small.error();
  EXPECT_GE(small->batches.size(), 3u) << "64 bones need at least three batches of 29";
  expectFaithful(r, *small, 29);
  EXPECT_GT(small->vertexCount(), r.vertexCount()) << "rings at batch seams are duplicated";
  Result<BatchedMesh> large = buildBatches(r, 2, 82);
  ASSERT_TRUE(large) << large.error();
  EXPECT_EQ(large->batches.size(), 1u);
  EXPECT_EQ(large->vertexCount(), r.vertexCount());
  expectFaithful(r, *large, 82);
}

TEST(Batching, ArmFitsOneBatchWithFourInfluenceSlots) {
  const scene::SkinnedRuntime r = runtimeOf(scene::makeArmModel());
  Result<BatchedMesh> b = buildBatches(r, 4, 29);
  ASSERT_TRUE(b) << b.error();
  EXPECT_EQ(b->batches.size(), 1u);
  expectFaithful(r, *b, 29);
}

// A batched vertex's influences go largest weight first; equal weights keep
// the order of the slots they came from, and unused slots repeat the first
// bone with weight 0.
TEST(Batching, InfluencesGoLargestFirstAndEqualWeightsKeepTheirSlotOrder) {
  scene::SkinnedRuntime r = runtimeOf(scene::makeArmModel());
  ASSERT_EQ(r.influences, 4u);
  ASSERT_GE(r.skeleton.parents.size(), 3u);
  const uint16_t joints[4] = {0, 1, 2, 0};
  const float weights[4] = {0.25f, 0.5f, 0.25f, 0.0f};
  for (size_t k = 0; k < 4; ++k) {
    r.joints[k] = joints[k];
    r.weights[k] = weights[k];
  }
  Result<BatchedMesh> b = buildBatches(r, 4, 29);
  ASSERT_TRUE(b) << b.error();
  expectFaithful(r, *b, 29);
  const auto first = std::find(b->sourceVertex.begin(), b->sourceVertex.end(), 0u);
  ASSERT_NE(first, b->sourceVertex.end());
  const size_t v = static_cast<size_t>(first - b->sourceVertex.begin());
  const std::vector<uint32_t>& palette = b->batches.at(0).paletteEntries;
  std::vector<std::pair<uint32_t, float>> got;
  for (size_t k = 0; k < 4; ++k) got.emplace_back(palette.at(b->localJoints[v * 4 + k]), b->weights[v * 4 + k]);
  const std::vector<std::pair<uint32_t, float>> want = {{1, 0.5f}, {0, 0.25f}, {2, 0.25f}, {1, 0.0f}};
  EXPECT_EQ(got, want);
}

TEST(Batching, RefusesTooFewInfluencesAndTooSmallBatches) {
  const scene::SkinnedRuntime r = runtimeOf(scene::makeChainRig(8));
  Result<BatchedMesh> one = buildBatches(r, 1, 29);
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().find("influences; the shader blends 1"), std::string::npos) << one.error();
  Result<BatchedMesh> tiny = buildBatches(r, 2, 1);
  ASSERT_FALSE(tiny);
  EXPECT_NE(tiny.error().find("needs 2 bones; a batch holds 1"), std::string::npos) << tiny.error();
  EXPECT_FALSE(buildBatches(r, 9, 29));
  EXPECT_TRUE(buildBatches(r, 8, 29)) << "eight bones: two registers of indices";
  EXPECT_FALSE(buildBatches(r, 2, 0));
  EXPECT_EQ(maxInfluences(r), 2u);
}

}  // namespace
}  // namespace skinview::vsskin
