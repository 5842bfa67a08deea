#pragma once
// The lines of the overlays, built on the CPU (no Vulkan): the ground grid
// and the skeleton of a pose, as OverlayVertex pairs (the vertex layout that
// render::OverlayRenderer draws). The skeleton's layout is worked out once per
// model; each frame then writes its lines into a caller-owned span, without
// allocating.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/mesh.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::view {

// One end of a line: a model-space position and an RGBA8 colour (R in the
// low byte), written as is (display space).
struct OverlayVertex {
  glm::vec3 position{0.0f};
  uint32_t rgba = 0xffffffffu;
};
static_assert(sizeof(OverlayVertex) == 16, "OverlayVertex is the vertex layout of shaders/overlay.vert");

// Packs a colour with components in [0, 1] (clamped) into OverlayVertex::rgba.
uint32_t packRgba8(const glm::vec4& color);

struct GroundGrid {
  std::vector<OverlayVertex> lines;  // vertex pairs
  scene::Bounds extent;              // the grid's square, for the camera's depth range
  float spacing = 0.0f;              // between neighbouring lines, scene units
};

// A square grid on the plane y = bounds.min.y, centred under the bounds and
// reaching 1.5 times past their larger horizontal half-extent (at least the
// bounding radius, so that a thin model still stands on a floor). Lines sit on
// multiples of a 1-2-5 spacing (10 to 25 lines a side), aligned with the model
// origin; the x axis (z = 0) is drawn red and the z axis (x = 0) blue when
// they cross the square.
GroundGrid groundGrid(const scene::Bounds& bounds);

// Which bones the skeleton overlay draws and how: the palette's bones (the
// joints; helper nodes of an imported scene are skipped, a joint links to its
// nearest joint ancestor).
struct SkeletonLayout {
  struct Segment {
    uint32_t bone = 0;                    // the segment's head (the joint's origin)
    std::optional<uint32_t> childBone;    // tail at this joint's origin; else along +y by lengths[bone]
  };
  std::vector<Segment> segments;
  std::vector<uint32_t> joints;  // each gets a small three-axis cross
  std::optional<uint32_t> highlight;
  float markerSize = 0.01f;      // half-length of a joint's cross, scene units

  // OverlayVertex count skeletonLines writes.
  uint32_t vertexCount() const;
};

// `highlight`: a bone whose segments are drawn in another colour (the bone of
// a weights heat map). `markerSize` as in SkeletonLayout.
SkeletonLayout skeletonLayout(const scene::SkinnedRuntime& runtime, std::optional<uint32_t> highlight,
                              float markerSize);

// Writes the skeleton of `modelPose` (model-space bone matrices, one per
// skeleton bone, as scene::sampleModelPose returns) into `out`, which must
// hold layout.vertexCount() vertices. Each segment is an octahedral bone:
// four lines from the head to a ring at a fifth of its length, the ring, and
// four lines on to the tail.
void skeletonLines(const SkeletonLayout& layout, std::span<const glm::mat4> modelPose,
                   std::span<const float> lengths, std::span<OverlayVertex> out);

}  // namespace skinview::view
