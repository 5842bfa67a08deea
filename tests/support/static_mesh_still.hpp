#pragma once
// Tests only: one still of a static mesh (no skeleton) drawn by MeshRenderer
// alone, for the tests of the mesh renderer itself (lighting, textures,
// submeshes) and the goldens of a pose the reference skinner made. Skinned
// models render through render::renderStill (the product's frame path).
#include <vulkan/vulkan.h>

#include <optional>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/image/image.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/util/result.hpp"
#include "engine/view/defaults.hpp"

namespace skinview::testing {

struct StaticStill {
  VkExtent2D size{640, 480};
  glm::vec4 background = view::kDefaultBackground;
  float azimuthDegrees = 35.0f;  // the goldens' three-quarter view
  float elevationDegrees = 20.0f;
  float fovYDegrees = view::kDefaultFovYDegrees;
  // What the camera frames; empty: the mesh's own bounds.
  std::optional<scene::Bounds> framing;
};

// One still of `mesh`, framed on `options.framing` or its bounds.
Result<image::Rgba8Image> renderStaticMesh(const gpu::Device& device, const scene::Mesh& mesh,
                                           const StaticStill& options);

}  // namespace skinview::testing
