#include "engine/vsskin/batching.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace skinview::vsskin {
namespace {

constexpr uint32_t kSlots = kMaxShaderInfluences;
// A vertex's influences as sortedInfluences gives them: up to every slot the
// runtime has.
using Influences = std::array<std::pair<float, uint16_t>, scene::kMaxInfluences>;

// The vertex's influences with non-zero weight, largest first.
uint32_t sortedInfluences(const scene::SkinnedRuntime& r, uint32_t v, Influences& out) {
  uint32_t n = 0;
  const size_t slots = r.influences;
  for (uint32_t k = 0; k < slots && n < out.size(); ++k) {
    const float w = r.weights[v * slots + k];
    if (w != 0.0f) out[n++] = {w, r.joints[v * slots + k]};
  }
  // Insertion sort, stable (equal weights keep their slot order): a vertex
  // has a few influences, and std::stable_sort would allocate a buffer for
  // each of a million vertices.
  for (uint32_t i = 1; i < n; ++i) {
    const std::pair<float, uint16_t> item = out[i];
    uint32_t j = i;
    for (; j > 0 && out[j - 1].first < item.first; --j) out[j] = out[j - 1];
    out[j] = item;
  }
  return n;
}

}  // namespace

uint32_t maxInfluences(const scene::SkinnedRuntime& runtime) {
  uint32_t most = 0;
  Influences influences{};
  for (uint32_t v = 0; v < runtime.vertexCount(); ++v) most = std::max(most, sortedInfluences(runtime, v, influences));
  return most;
}

Result<BatchedMesh> buildBatches(const scene::SkinnedRuntime& runtime, uint32_t influences, uint32_t bonesPerBatch) {
  if (influences < 1 || influences > kSlots) {
    return makeError("a shader blends 1 to " + std::to_string(kSlots) + " bones, not " + std::to_string(influences));
  }
  if (bonesPerBatch < 1) return makeError("the constant file has no room for a single bone");
  BatchedMesh out;
  out.influences = influences;
  const uint32_t vertexCount = static_cast<uint32_t>(runtime.vertexCount());
  // Each vertex's influences, largest first, kSlots per vertex.
  std::vector<std::pair<float, uint16_t>> sorted(size_t{vertexCount} * kSlots);
  std::vector<uint32_t> used(vertexCount);
  Influences scratch{};
  for (uint32_t v = 0; v < vertexCount; ++v) {
    used[v] = sortedInfluences(runtime, v, scratch);
    if (used[v] > influences) {
      return makeError("vertex " + std::to_string(v) + " has " + std::to_string(used[v]) +
                       " influences; the shader blends " + std::to_string(influences) +
                       " (the model needs a shader for " + std::to_string(maxInfluences(runtime)) + ")");
    }
    if (used[v] == 0) return makeError("vertex " + std::to_string(v) + " has no influence with a non-zero weight");
    std::copy(scratch.begin(), scratch.begin() + used[v], sorted.begin() + static_cast<std::ptrdiff_t>(size_t{v} * kSlots));
  }

  std::vector<scene::Submesh> ranges = runtime.submeshes;
  if (ranges.empty()) ranges.push_back({0, static_cast<uint32_t>(runtime.indices.size()), std::nullopt});

  for (const scene::Submesh& range : ranges) {
    SkinBatch batch;
    std::unordered_map<uint32_t, uint32_t> localBone;   // palette entry -> batch-local index
    std::unordered_map<uint32_t, uint32_t> localVertex;  // runtime vertex -> batched vertex
    auto close = [&] {
      if (batch.indexCount) {
        batch.vertexCount = static_cast<uint32_t>(out.sourceVertex.size()) - batch.firstVertex;
        out.batches.push_back(batch);
      }
      batch = SkinBatch{};
      batch.firstIndex = static_cast<uint32_t>(out.indices.size());
      batch.firstVertex = static_cast<uint32_t>(out.sourceVertex.size());
      batch.material = range.material;
      localBone.clear();
      localVertex.clear();
    };
    close();
    for (uint32_t t = range.firstIndex; t < range.firstIndex + range.indexCount; t += 3) {
      // The bones this triangle adds to the batch.
      std::vector<uint32_t> fresh;
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t v = runtime.indices[t + k];
        for (uint32_t i = 0; i < used[v]; ++i) {
          const uint32_t entry = sorted[size_t{v} * kSlots + i].second;
          if (!localBone.count(entry) && std::find(fresh.begin(), fresh.end(), entry) == fresh.end()) fresh.push_back(entry);
        }
      }
      if (localBone.size() + fresh.size() > bonesPerBatch) {
        close();
        fresh.clear();
        for (uint32_t k = 0; k < 3; ++k) {
          const uint32_t v = runtime.indices[t + k];
          for (uint32_t i = 0; i < used[v]; ++i) {
            const uint32_t entry = sorted[size_t{v} * kSlots + i].second;
            if (std::find(fresh.begin(), fresh.end(), entry) == fresh.end()) fresh.push_back(entry);
          }
        }
        if (fresh.size() > bonesPerBatch) {
          return makeError("triangle " + std::to_string(t / 3) + " needs " + std::to_string(fresh.size()) +
                           " bones; a batch holds " + std::to_string(bonesPerBatch));
        }
      }
      for (uint32_t entry : fresh) {
        localBone.emplace(entry, static_cast<uint32_t>(batch.paletteEntries.size()));
        batch.paletteEntries.push_back(entry);
      }
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t v = runtime.indices[t + k];
        auto [it, added] = localVertex.try_emplace(v, static_cast<uint32_t>(out.sourceVertex.size()));
        if (added) {
          out.sourceVertex.push_back(v);
          for (uint32_t i = 0; i < influences; ++i) {
            const bool real = i < used[v];
            const uint32_t entry = real ? sorted[size_t{v} * kSlots + i].second : sorted[size_t{v} * kSlots].second;
            out.localJoints.push_back(static_cast<uint8_t>(localBone.at(entry)));
            out.weights.push_back(real ? sorted[size_t{v} * kSlots + i].first : 0.0f);
          }
        }
        out.indices.push_back(it->second);
      }
      batch.indexCount += 3;
    }
    close();
  }
  return out;
}

}  // namespace skinview::vsskin
