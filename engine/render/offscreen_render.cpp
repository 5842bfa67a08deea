#include "engine/render/offscreen_render.hpp"

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::render {

Result<OffscreenRenderer> OffscreenRenderer::create(const gpu::Device& device, VkExtent2D size,
                                                    VkSampleCountFlagBits samples, gpu::OffscreenReadback readback) {
  Result<gpu::OffscreenTarget> target = gpu::createOffscreenTarget(device, size, samples, readback);
  if (!target) return target.failure();

  OffscreenRenderer r;
  r.device_ = &device;
  r.target_ = std::move(target).value();

  r.pool_ = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  r.cmd_ = gpu::allocateCommandBuffer(device, r.pool_);
  r.fence_ = gpu::createFence(device);
  return r;
}

image::Rgba8Image OffscreenRenderer::render(const MeshRenderer& mesh, const glm::vec4& clearColor) {
  return render([&mesh](VkCommandBuffer cmd, VkExtent2D extent) { mesh.record(cmd, extent); }, clearColor);
}

void recordOffscreenFrame(VkCommandBuffer cmd, const gpu::OffscreenTarget& target, const DrawRecorder& record,
                          const glm::vec4& clearColor, bool readback) {
  VkClearValue clears[2]{};
  clears[0].color = {{clearColor.r, clearColor.g, clearColor.b, clearColor.a}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo pass{};
  pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  pass.renderPass = target.renderPass();
  pass.framebuffer = target.framebuffer();
  pass.renderArea = {{0, 0}, target.extent()};
  pass.clearValueCount = 2;
  pass.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  record(cmd, target.extent());
  vkCmdEndRenderPass(cmd);
  if (readback) target.recordReadback(cmd);
}

void OffscreenRenderer::renderInto(const DrawRecorder& record, const glm::vec4& clearColor, image::Rgba8Image& out,
                                   StageTimes* times) {
  draw(record, clearColor, times);
  readInto(out, times);
}

void OffscreenRenderer::draw(const DrawRecorder& record, const glm::vec4& clearColor, StageTimes* times,
                             bool readback) {
  const StageTimer drawTime(times, "draw (record, submit, wait)");
  // The previous frame's fence wait guarantees cmd_ is no longer executing.
  gpu::beginOneTimeCommands(cmd_);
  recordOffscreenFrame(cmd_, target_, record, clearColor, readback);
  VK_CHECK(vkEndCommandBuffer(cmd_));
  gpu::submitAndWait(*device_, cmd_, fence_);
}

void OffscreenRenderer::copyToReadback(StageTimes* times) {
  if (target_.readsInPlace()) return;  // the pixels are in host memory already
  const StageTimer copyTime(times, "copy to the readback buffer");
  // The render pass's dependency to VK_SUBPASS_EXTERNAL orders its colour
  // writes before this copy, a later submission to the same queue.
  gpu::beginOneTimeCommands(cmd_);
  target_.recordReadback(cmd_);
  VK_CHECK(vkEndCommandBuffer(cmd_));
  gpu::submitAndWait(*device_, cmd_, fence_);
}

void OffscreenRenderer::readInto(image::Rgba8Image& out, StageTimes* times) const {
  const StageTimer readbackTime(times, "readback (copy out of mapped memory)");
  target_.readPixelsInto(out);
}

image::Rgba8Image OffscreenRenderer::render(const DrawRecorder& record, const glm::vec4& clearColor) {
  image::Rgba8Image picture;
  renderInto(record, clearColor, picture);
  return picture;
}

Result<image::Rgba8Image> renderStill(const gpu::Device& device, const scene::SkinnedRuntime& runtime,
                                      const StillRequest& request) {
  Result<OffscreenRenderer> target = OffscreenRenderer::create(device, request.size, request.samples);
  if (!target) return target.failure();
  Result<scene::Bounds> bounds =
      request.framing ? Result<scene::Bounds>(*request.framing) : scene::framingBounds(runtime, request.animation);
  if (!bounds) return bounds.failure();
  SceneRendererDesc desc = request.scene;
  desc.pass = target->target().passInfo();
  desc.bounds = *bounds;
  Result<SceneRenderer> scene = SceneRenderer::create(device, runtime, desc);
  if (!scene) return scene.failure();
  const float aspect = static_cast<float>(request.size.width) / static_cast<float>(request.size.height);
  const view::OrbitCamera camera = view::frameBounds(*bounds, aspect, request.azimuthDegrees,
                                                     request.elevationDegrees, request.fovYDegrees);
  if (auto prepared = scene->prepareFrame(request.animation, request.seconds, camera, aspect); !prepared) {
    return prepared.failure();
  }
  image::Rgba8Image picture;
  target->renderInto([&scene](VkCommandBuffer cmd, VkExtent2D size) { scene->record(cmd, size); },
                     desc.look.background, picture);
  return picture;
}

image::TextChunks rendererMetadata(const gpu::Device& device) {
  const gpu::PhysicalDeviceInfo& info = device.info();
  return {
      {"Software", "skinview " SKINVIEW_VERSION},
      {"Renderer", info.name},
      {"Driver", info.driverName + " " + gpu::driverDescription(info)},
      {"Vulkan", gpu::apiVersionString(info.apiVersion)},
  };
}

}  // namespace skinview::render
