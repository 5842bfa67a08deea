#include "engine/gpu/offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/render_pass.hpp"

namespace skinview::gpu {

Result<void> validateOffscreenExtent(VkExtent2D extent, const VkPhysicalDeviceLimits& limits) {
  const uint32_t maxWidth =
      std::min({kMaxOffscreenDimension, limits.maxFramebufferWidth, limits.maxImageDimension2D});
  const uint32_t maxHeight =
      std::min({kMaxOffscreenDimension, limits.maxFramebufferHeight, limits.maxImageDimension2D});
  if (extent.width < 1 || extent.height < 1 || extent.width > maxWidth || extent.height > maxHeight) {
    return makeError("image size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                     " is outside 1x1.." + std::to_string(maxWidth) + "x" + std::to_string(maxHeight));
  }
  return {};
}

Result<OffscreenTarget> createOffscreenTarget(const Device& device, VkExtent2D extent, VkSampleCountFlagBits samples,
                                              OffscreenReadback readback, uint32_t slots) {
  if (auto valid = validateOffscreenExtent(extent, device.limits()); !valid) return valid.failure();
  if (auto supported = sampleCountFlag(device, static_cast<uint32_t>(samples)); !supported) {
    return supported.failure();
  }
  const bool multisampled = samples != VK_SAMPLE_COUNT_1_BIT;
  slots = std::clamp<uint32_t>(slots, 1, kMaxOffscreenSlots);

  OffscreenTarget target;
  target.extent_ = extent;
  target.samples_ = samples;
  const VkFormat depthFormat = chooseDepthFormat(device);
  // In place only on a CPU device: on a GPU, drawing into linear host memory
  // costs more than the copy out of an optimal image. Every slot is read the
  // same way (one render pass, one final layout).
  std::vector<ImageResource> colors;
  if (readback == OffscreenReadback::Automatic && device.info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
    for (uint32_t k = 0; k < slots; ++k) {
      std::optional<ImageResource> hostColor = createHostReadImage(
          device, {extent, kOffscreenColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                   VK_SAMPLE_COUNT_1_BIT});
      if (!hostColor) break;
      colors.push_back(std::move(*hostColor));
    }
    if (colors.size() != slots) colors.clear();
  }
  target.readsInPlace_ = !colors.empty();
  while (colors.size() < slots) {
    colors.push_back(createImage(device, {extent, kOffscreenColorFormat,
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                          VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT}));
  }
  if (multisampled) {
    target.multisampleColor_ = createImage(
        device, {extent, kOffscreenColorFormat,
                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                 VK_IMAGE_ASPECT_COLOR_BIT, samples});
  }
  // Depth is never read after the pass: transient.
  target.depth_ = createImage(device, {extent, depthFormat,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                                       VK_IMAGE_ASPECT_DEPTH_BIT, samples});
  RenderPassDesc pass;
  pass.colorFormat = kOffscreenColorFormat;
  pass.depthFormat = depthFormat;
  pass.colorFinalLayout = target.readsInPlace_ ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  pass.samples = samples;
  target.renderPass_ = createColorDepthRenderPass(device, pass);

  for (ImageResource& color : colors) {
    OffscreenTarget::Slot slot;
    slot.color = std::move(color);
    slot.framebuffer =
        createColorDepthFramebuffer(device, target.renderPass_, extent, slot.color.view, target.depth_.view,
                                    multisampled ? target.multisampleColor_.view.get() : VK_NULL_HANDLE);
    if (!target.readsInPlace_) {
      slot.readback = createBuffer(device, VkDeviceSize{extent.width} * extent.height * 4,
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostRead);
    }
    target.slots_.push_back(std::move(slot));
  }
  return target;
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd, uint32_t slot) const {
  if (readsInPlace_) return;
  const Slot& s = slots_[slot];
  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = 0;  // tightly packed rows
  region.bufferImageHeight = 0;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyImageToBuffer(cmd, s.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback.buffer, 1, &region);

  recordHostReadBarrier(cmd, s.readback.buffer);
}

image::Rgba8View OffscreenTarget::pixels(uint32_t slot) const {
  // Host-coherent memory: no invalidate needed after the fence.
  const Slot& s = slots_[slot];
  if (readsInPlace_) return {s.color.mapped, extent_.width, extent_.height, static_cast<size_t>(s.color.rowPitch)};
  return {static_cast<const uint8_t*>(s.readback.mapped), extent_.width, extent_.height, size_t{extent_.width} * 4};
}

void OffscreenTarget::readPixelsInto(image::Rgba8Image& out, uint32_t slot) const {
  if (out.width != extent_.width || out.height != extent_.height) out = image::Rgba8Image(extent_.width, extent_.height);
  const image::Rgba8View view = pixels(slot);
  const size_t rowBytes = size_t{extent_.width} * 4;
  if (view.rowBytes == rowBytes) {
    std::memcpy(out.pixels.data(), view.pixels, out.pixels.size());
    return;
  }
  for (uint32_t y = 0; y < extent_.height; ++y) std::memcpy(out.pixels.data() + y * rowBytes, view.row(y), rowBytes);
}

image::Rgba8Image OffscreenTarget::readPixels(uint32_t slot) const {
  image::Rgba8Image image;
  readPixelsInto(image, slot);
  return image;
}

}  // namespace skinview::gpu
