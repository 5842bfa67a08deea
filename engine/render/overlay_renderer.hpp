#pragma once
// OverlayRenderer: coloured line lists drawn over a frame (the ground grid,
// the skeleton; shaders/overlay.*), into any colour + depth pass. Two lists
// per frame: one depth-tested against the surfaces already drawn (hidden
// behind them), one drawn on top of everything (visible through the mesh).
// The vertices live in one persistently mapped buffer sized at creation, so a
// frame allocates nothing; it holds one copy of the lines per frame in flight
// (FrameCopies).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/render/frame_copies.hpp"
#include "engine/view/overlay_geometry.hpp"

namespace skinview::render {

class OverlayRenderer {
 public:
  OverlayRenderer() = default;  // empty; usable once assigned from create()

  // Room for `maxVertices` line ends in both lists together, in each of
  // `framesInFlight` copies (1 or 2; std::invalid_argument otherwise).
  // Throws gpu::VulkanError on a failed Vulkan call.
  static OverlayRenderer create(const gpu::Device& device, const gpu::PassInfo& pass, uint32_t maxVertices,
                                uint32_t framesInFlight = 1);

  // Moves to the next frame's copy (as MeshRenderer::beginFrame).
  void beginFrame() { frames_.advance(); }

  // This frame's lines, into the current copy: pairs of vertices (an even
  // count each); together at most maxVertices (throws std::invalid_argument
  // otherwise). No submitted frame reading that copy may still be executing.
  void setLines(std::span<const view::OverlayVertex> depthTested, std::span<const view::OverlayVertex> onTop);
  void setViewProjection(const glm::mat4& viewProjection) { viewProjection_ = viewProjection; }

  // Record inside the pass: the depth-tested list after the surfaces, the
  // on-top list last.
  void recordDepthTested(VkCommandBuffer cmd, VkExtent2D extent) const;
  void recordOnTop(VkCommandBuffer cmd, VkExtent2D extent) const;

 private:
  void recordRange(VkCommandBuffer cmd, VkExtent2D extent, VkPipeline pipeline, uint32_t first, uint32_t count) const;

  // Members in creation order: destroyed in reverse, the pipelines first.
  gpu::BufferResource vertices_;
  uint32_t capacity_ = 0;
  gpu::PipelineLayout layout_;
  gpu::Pipeline depthTestedPipeline_;
  gpu::Pipeline onTopPipeline_;
  uint32_t depthTestedCount_ = 0;
  uint32_t onTopCount_ = 0;
  glm::mat4 viewProjection_{1.0f};
  FrameCopies frames_;
};

}  // namespace skinview::render
