#include "engine/render/offscreen_render.hpp"

#include <stdexcept>
#include <utility>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::render {

Result<OffscreenRenderer> OffscreenRenderer::create(const gpu::Device& device, VkExtent2D size,
                                                    VkSampleCountFlagBits samples, gpu::OffscreenReadback readback,
                                                    uint32_t slots) {
  Result<gpu::OffscreenTarget> target = gpu::createOffscreenTarget(device, size, samples, readback, slots);
  if (!target) return target.failure();

  OffscreenRenderer r;
  r.device_ = &device;
  r.target_ = std::move(target).value();

  r.pool_ = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  for (uint32_t s = 0; s < r.target_.slots(); ++s) {
    r.commands_.push_back(gpu::allocateCommandBuffer(device, r.pool_));
    r.fences_.push_back(gpu::createFence(device));
  }
  return r;
}

OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&& other) noexcept { *this = std::move(other); }

OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&& other) noexcept {
  if (this != &other) {
    waitForAll();
    device_ = other.device_;
    target_ = std::move(other.target_);
    pool_ = std::move(other.pool_);
    commands_ = std::move(other.commands_);
    fences_ = std::move(other.fences_);
    next_ = other.next_;
    finished_ = other.finished_;
    pending_ = std::exchange(other.pending_, 0u);
  }
  return *this;
}

OffscreenRenderer::~OffscreenRenderer() { waitForAll(); }

void OffscreenRenderer::waitForAll() noexcept {
  // A wait that fails (device lost) has nothing left to protect.
  try {
    while (pending_ > 0) wait();
  } catch (...) {
    pending_ = 0;
  }
}

image::Rgba8Image OffscreenRenderer::render(const MeshRenderer& mesh, const glm::vec4& clearColor) {
  return render([&mesh](VkCommandBuffer cmd, VkExtent2D extent) { mesh.record(cmd, extent); }, clearColor);
}

void recordOffscreenFrame(VkCommandBuffer cmd, const gpu::OffscreenTarget& target, const DrawRecorder& record,
                          const glm::vec4& clearColor, bool readback, uint32_t slot) {
  VkClearValue clears[2]{};
  clears[0].color = {{clearColor.r, clearColor.g, clearColor.b, clearColor.a}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo pass{};
  pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  pass.renderPass = target.renderPass();
  pass.framebuffer = target.framebuffer(slot);
  pass.renderArea = {{0, 0}, target.extent()};
  pass.clearValueCount = 2;
  pass.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  record(cmd, target.extent());
  vkCmdEndRenderPass(cmd);
  if (readback) target.recordReadback(cmd, slot);
}

void OffscreenRenderer::renderInto(const DrawRecorder& record, const glm::vec4& clearColor, image::Rgba8Image& out,
                                   StageTimes* times) {
  draw(record, clearColor, times);
  readInto(out, times);
}

void OffscreenRenderer::draw(const DrawRecorder& record, const glm::vec4& clearColor, StageTimes* times,
                             bool readback) {
  const StageTimer drawTime(times, "draw (record, submit, wait)");
  submit(record, clearColor, readback);
  while (pending_ > 0) wait();  // this frame is the last one waited for
}

void OffscreenRenderer::submit(const DrawRecorder& record, const glm::vec4& clearColor, bool readback) {
  // Every slot holds a frame on the device: the oldest, in next_, goes first
  // (its fence: its command buffer and colour image are free again).
  if (pending_ == target_.slots()) wait();
  // Frames in flight share the depth and multisampled colour images: the
  // render pass's external dependency orders one frame's use after the
  // previous one's on the queue.
  VkCommandBuffer cmd = commands_[next_];
  gpu::beginOneTimeCommands(cmd);
  recordOffscreenFrame(cmd, target_, record, clearColor, readback, next_);
  VK_CHECK(vkEndCommandBuffer(cmd));
  gpu::submit(*device_, cmd, fences_[next_]);
  next_ = (next_ + 1) % target_.slots();
  ++pending_;
}

void OffscreenRenderer::wait() {
  if (pending_ == 0) return;
  const uint32_t oldest = (next_ + target_.slots() - pending_) % target_.slots();
  gpu::waitForFence(*device_, fences_[oldest]);
  --pending_;
  finished_ = oldest;
}

void OffscreenRenderer::copyToReadback(StageTimes* times) {
  if (target_.readsInPlace()) return;  // the pixels are in host memory already
  if (pending_ > 0) throw std::logic_error("OffscreenRenderer::copyToReadback with frames still on the device");
  const StageTimer copyTime(times, "copy to the readback buffer");
  // The render pass's dependency to VK_SUBPASS_EXTERNAL orders its colour
  // writes before this copy, a later submission to the same queue.
  VkCommandBuffer cmd = commands_[finished_];
  gpu::beginOneTimeCommands(cmd);
  target_.recordReadback(cmd, finished_);
  VK_CHECK(vkEndCommandBuffer(cmd));
  gpu::submitAndWait(*device_, cmd, fences_[finished_]);
}

void OffscreenRenderer::readInto(image::Rgba8Image& out, StageTimes* times) const {
  const StageTimer readbackTime(times, "readback (copy out of mapped memory)");
  target_.readPixelsInto(out, finished_);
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
