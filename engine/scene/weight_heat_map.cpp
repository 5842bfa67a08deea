#include "engine/scene/weight_heat_map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>

namespace skinview::scene {
namespace {

constexpr uint32_t kRampTexels = 256;

// The inverse of the SRGB image decode: the byte that samples back to `v`.
uint8_t encodeSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(s * 255.0f));
}

}  // namespace

Result<uint32_t> findBoneArgument(const anim::Skeleton& skeleton, const std::string& nameOrIndex) {
  if (std::optional<uint32_t> byName = skeleton.findBone(nameOrIndex)) return *byName;
  uint32_t index = 0;
  const char* end = nameOrIndex.data() + nameOrIndex.size();
  const auto [ptr, ec] = std::from_chars(nameOrIndex.data(), end, index);
  if (!nameOrIndex.empty() && ec == std::errc() && ptr == end) {
    if (index < skeleton.boneCount()) return index;
    return makeError("bone " + nameOrIndex + " does not exist (the skeleton has " +
                     std::to_string(skeleton.boneCount()) + " bones, 0.." + std::to_string(skeleton.boneCount() - 1) +
                     ")");
  }
  std::string list;
  const uint32_t shown = std::min<uint32_t>(skeleton.boneCount(), 40);
  for (uint32_t b = 0; b < shown; ++b) list += (b ? ", " : "") + std::to_string(b) + " '" + skeleton.names[b] + "'";
  if (shown < skeleton.boneCount()) list += ", ...";
  return makeError("no bone named '" + nameOrIndex + "' (bones: " + list + ")");
}

std::vector<float> boneWeights(const SkinnedRuntime& runtime, uint32_t bone) {
  std::vector<float> weights(runtime.vertexCount(), 0.0f);
  for (size_t v = 0; v < weights.size(); ++v) {
    for (uint32_t i = 0; i < runtime.influences; ++i) {
      const size_t slot = v * runtime.influences + i;
      if (runtime.paletteBones[runtime.joints[slot]] == bone) weights[v] += runtime.weights[slot];
    }
  }
  return weights;
}

glm::vec3 heatColor(float w) {
  static const glm::vec3 stops[] = {
      {0.05f, 0.08f, 0.45f}, {0.00f, 0.55f, 0.90f}, {0.10f, 0.80f, 0.25f}, {1.00f, 0.85f, 0.05f}, {0.90f, 0.12f, 0.05f}};
  const float x = std::clamp(w, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(x), 3);
  return glm::mix(stops[i], stops[i + 1], x - static_cast<float>(i));
}

SkinnedRuntime weightHeatMapRuntime(const SkinnedRuntime& runtime, uint32_t bone) {
  SkinnedRuntime heat = runtime;
  const std::vector<float> weights = boneWeights(runtime, bone);
  heat.texcoords.resize(weights.size());
  for (size_t v = 0; v < weights.size(); ++v) heat.texcoords[v] = {std::clamp(weights[v], 0.0f, 1.0f), 0.5f};
  heat.colors.assign(weights.size(), glm::vec4(1.0f));

  auto library = std::make_shared<MaterialLibrary>();
  Texture ramp;
  ramp.name = "weights heat ramp";
  ramp.width = kRampTexels;
  ramp.height = 1;
  ramp.rgba.resize(kRampTexels * 4);
  for (uint32_t t = 0; t < kRampTexels; ++t) {
    // Texel centres at (t + 0.5) / 256: with linear filtering and clamping,
    // u = w samples the ramp at w (to within half a texel at the ends).
    const glm::vec3 c = heatColor((static_cast<float>(t) + 0.5f) / kRampTexels);
    ramp.rgba[t * 4 + 0] = encodeSrgb(c.r);
    ramp.rgba[t * 4 + 1] = encodeSrgb(c.g);
    ramp.rgba[t * 4 + 2] = encodeSrgb(c.b);
    ramp.rgba[t * 4 + 3] = 255;
  }
  ramp.sampler.mipmapFilter = std::nullopt;
  ramp.sampler.wrapS = TextureWrap::ClampToEdge;
  ramp.sampler.wrapT = TextureWrap::ClampToEdge;
  library->textures.push_back(std::move(ramp));
  library->materials.push_back({"weights of " + runtime.skeleton.names[bone], glm::vec4(1.0f), 0u});
  heat.materials = std::move(library);
  if (heat.submeshes.empty()) heat.submeshes.push_back({0, static_cast<uint32_t>(heat.indices.size()), std::nullopt});
  for (Submesh& s : heat.submeshes) s.material = 0u;
  return heat;
}

}  // namespace skinview::scene
