#include "engine/view/overlay_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skinview::view {
namespace {

constexpr uint32_t kVerticesPerSegment = 24;  // 12 lines
constexpr uint32_t kVerticesPerJoint = 6;     // 3 lines

const uint32_t kGridColor = packRgba8({0.42f, 0.43f, 0.46f, 1.0f});
const uint32_t kGridMajorColor = packRgba8({0.55f, 0.56f, 0.60f, 1.0f});
const uint32_t kAxisXColor = packRgba8({0.78f, 0.30f, 0.30f, 1.0f});
const uint32_t kAxisZColor = packRgba8({0.30f, 0.45f, 0.85f, 1.0f});
const uint32_t kBoneColor = packRgba8({0.98f, 0.84f, 0.30f, 1.0f});
const uint32_t kHighlightColor = packRgba8({1.0f, 0.35f, 0.95f, 1.0f});
const uint32_t kJointColor = packRgba8({0.95f, 0.97f, 1.0f, 1.0f});

// The smallest 1, 2 or 5 times a power of ten that is at least `raw`.
float niceSpacing(float raw) {
  const float decade = std::pow(10.0f, std::floor(std::log10(raw)));
  for (float step : {1.0f, 2.0f, 5.0f, 10.0f}) {
    if (step * decade >= raw * 0.999f) return step * decade;
  }
  return 10.0f * decade;
}

void line(std::vector<OverlayVertex>& out, const glm::vec3& a, const glm::vec3& b, uint32_t rgba) {
  out.push_back({a, rgba});
  out.push_back({b, rgba});
}

glm::vec3 origin(const glm::mat4& m) { return glm::vec3(m[3]); }

}  // namespace

uint32_t packRgba8(const glm::vec4& color) {
  uint32_t packed = 0;
  for (int c = 0; c < 4; ++c) {
    const float v = std::clamp(color[c], 0.0f, 1.0f);
    packed |= static_cast<uint32_t>(std::lround(v * 255.0f)) << (8 * c);
  }
  return packed;
}

GroundGrid groundGrid(const scene::Bounds& bounds) {
  const glm::vec3 extent = bounds.max - bounds.min;
  const float half = std::max(1.5f * 0.5f * std::max(extent.x, extent.z), std::max(bounds.radius(), 1e-3f));
  GroundGrid grid;
  grid.spacing = niceSpacing(2.0f * half / 20.0f);
  const glm::vec3 c = bounds.center();
  const float y = bounds.min.y;
  // Lines on multiples of the spacing, covering [c - half, c + half].
  const auto firstLine = [&](float centre) { return static_cast<int64_t>(std::floor((centre - half) / grid.spacing)); };
  const auto lastLine = [&](float centre) { return static_cast<int64_t>(std::ceil((centre + half) / grid.spacing)); };
  const int64_t x0 = firstLine(c.x), x1 = lastLine(c.x), z0 = firstLine(c.z), z1 = lastLine(c.z);
  const float minX = static_cast<float>(x0) * grid.spacing, maxX = static_cast<float>(x1) * grid.spacing;
  const float minZ = static_cast<float>(z0) * grid.spacing, maxZ = static_cast<float>(z1) * grid.spacing;
  for (int64_t i = x0; i <= x1; ++i) {  // lines of constant x, along z
    const float x = static_cast<float>(i) * grid.spacing;
    line(grid.lines, {x, y, minZ}, {x, y, maxZ}, i == 0 ? kAxisZColor : (i % 5 == 0 ? kGridMajorColor : kGridColor));
  }
  for (int64_t i = z0; i <= z1; ++i) {  // lines of constant z, along x
    const float z = static_cast<float>(i) * grid.spacing;
    line(grid.lines, {minX, y, z}, {maxX, y, z}, i == 0 ? kAxisXColor : (i % 5 == 0 ? kGridMajorColor : kGridColor));
  }
  grid.extent = {{minX, y, minZ}, {maxX, y, maxZ}};
  return grid;
}

uint32_t SkeletonLayout::vertexCount() const {
  return static_cast<uint32_t>(segments.size()) * kVerticesPerSegment + static_cast<uint32_t>(joints.size()) * kVerticesPerJoint;
}

SkeletonLayout skeletonLayout(const scene::SkinnedRuntime& runtime, std::optional<uint32_t> highlight,
                              float markerSize) {
  const anim::Skeleton& s = runtime.skeleton;
  std::vector<bool> isJoint(s.boneCount(), false);
  for (uint32_t bone : runtime.paletteBones) {
    if (bone < isJoint.size()) isJoint[bone] = true;
  }
  SkeletonLayout layout;
  layout.highlight = highlight;
  layout.markerSize = markerSize;
  for (uint32_t b = 0; b < s.boneCount(); ++b) {
    if (!isJoint[b]) continue;
    layout.joints.push_back(b);
    if (b < s.lengths.size() && s.lengths[b] > 0.0f) layout.segments.push_back({b, std::nullopt});
    // Link to the nearest joint ancestor; bones of known length already
    // reach their children (the native convention puts a child at the tip).
    int32_t p = s.parents[b];
    while (p >= 0 && !isJoint[static_cast<size_t>(p)]) p = s.parents[static_cast<size_t>(p)];
    const bool parentReachesChild = p >= 0 && static_cast<size_t>(p) < s.lengths.size() && s.lengths[static_cast<size_t>(p)] > 0.0f;
    if (p >= 0 && !parentReachesChild) {
      layout.segments.push_back({static_cast<uint32_t>(p), b});
    }
  }
  return layout;
}

void skeletonLines(const SkeletonLayout& layout, std::span<const glm::mat4> modelPose, std::span<const float> lengths,
                   std::span<OverlayVertex> out) {
  if (out.size() < layout.vertexCount()) {
    throw std::invalid_argument("skeletonLines: room for " + std::to_string(out.size()) + " vertices, " +
                                std::to_string(layout.vertexCount()) + " needed");
  }
  size_t n = 0;
  auto put = [&](const glm::vec3& a, const glm::vec3& b, uint32_t rgba) {
    out[n++] = {a, rgba};
    out[n++] = {b, rgba};
  };
  for (const SkeletonLayout::Segment& segment : layout.segments) {
    const glm::mat4& m = modelPose[segment.bone];
    const glm::vec3 head = origin(m);
    const glm::vec3 tail = segment.childBone ? origin(modelPose[*segment.childBone])
                                             : glm::vec3(m * glm::vec4(0.0f, lengths[segment.bone], 0.0f, 1.0f));
    // A bone's own segments, and for imported skeletons the link that ends at
    // it (a leaf joint owns no segment).
    const bool highlighted =
        layout.highlight && (*layout.highlight == segment.bone || segment.childBone == layout.highlight);
    const uint32_t rgba = highlighted ? kHighlightColor : kBoneColor;
    const glm::vec3 axis = tail - head;
    const float length = glm::length(axis);
    // Two directions across the bone: any vector not parallel to it, made
    // perpendicular. A zero-length bone degenerates to a point (lines of
    // zero length draw nothing), which is what it is.
    const glm::vec3 d = length > 0.0f ? axis / length : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 helper = std::abs(d.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec3 u = glm::normalize(glm::cross(d, helper)) * (0.1f * length);
    const glm::vec3 v = glm::cross(d, u);
    const glm::vec3 ringCentre = head + 0.2f * axis;
    const glm::vec3 ring[4] = {ringCentre + u, ringCentre + v, ringCentre - u, ringCentre - v};
    for (int i = 0; i < 4; ++i) {
      put(head, ring[i], rgba);
      put(ring[i], ring[(i + 1) % 4], rgba);
      put(ring[i], tail, rgba);
    }
  }
  for (uint32_t joint : layout.joints) {
    const glm::mat4& m = modelPose[joint];
    const glm::vec3 o = origin(m);
    const uint32_t rgba = layout.highlight == joint ? kHighlightColor : kJointColor;
    for (int axis = 0; axis < 3; ++axis) {
      glm::vec3 e(0.0f);
      e[axis] = layout.markerSize;
      put(o - e, o + e, rgba);
    }
  }
}

}  // namespace skinview::view
