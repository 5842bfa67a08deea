#include "engine/gpu/swapchain.hpp"

#include <algorithm>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::gpu {
namespace {

VkPresentModeKHR choosePresentMode(const Device& device, VkSurfaceKHR surface, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always supported
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count, modes.data()));
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR}) {
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

}  // namespace

VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& available) {
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
    for (const VkSurfaceFormatKHR& f : available) {
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    }
  }
  return available.front();
}

Result<SwapchainTarget> SwapchainTarget::create(const Device& device, VkSurfaceKHR surface,
                                                VkExtent2D framebufferSize, const SwapchainOptions& options) {
  VkBool32 canPresent = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.graphicsQueueFamily(), surface, &canPresent));
  if (!canPresent) {
    return makeError("the graphics queue of " + device.info().name + " cannot present to this window's surface");
  }
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, formats.data()));
  if (formats.empty()) return makeError("the window's surface offers no image format");
  Result<VkSampleCountFlagBits> samples = sampleCountFlag(device, static_cast<uint32_t>(options.samples));
  if (!samples) return samples.failure();

  SwapchainTarget t;
  t.device_ = &device;
  t.surface_ = surface;
  t.options_ = options;
  const VkSurfaceFormatKHR format = chooseSurfaceFormat(formats);
  t.format_ = format.format;
  t.colorSpace_ = format.colorSpace;
  t.depthFormat_ = chooseDepthFormat(device);
  t.presentMode_ = choosePresentMode(device, surface, options.vsync);
  t.samples_ = options.samples;
  RenderPassDesc pass;
  pass.colorFormat = t.format_;
  pass.depthFormat = t.depthFormat_;
  pass.colorFinalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  pass.samples = t.samples_;
  t.renderPass_ = createColorDepthRenderPass(device, pass);
  t.recreate(framebufferSize);
  return t;
}

SwapchainTarget::~SwapchainTarget() {
  // In-flight presentation may still use the images and semaphores.
  if (device_ != nullptr && swapchain_.get() != VK_NULL_HANDLE) vkDeviceWaitIdle(*device_);
}

void SwapchainTarget::destroyImages() {
  framebuffers_.clear();
  views_.clear();
  renderFinished_.clear();
  depth_ = {};
  multisampleColor_ = {};
  images_.clear();
}

void SwapchainTarget::recreate(VkExtent2D framebufferSize) {
  const Device& device = *device_;
  VK_CHECK(vkDeviceWaitIdle(device));
  destroyImages();

  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical(), surface_, &caps));
  // currentExtent is the window's size when the platform fixes it (X11 does);
  // 0xFFFFFFFF means the swapchain decides.
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(framebufferSize.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(framebufferSize.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  extent_ = extent;
  if (extent.width == 0 || extent.height == 0) {
    swapchain_ = {};  // minimised: nothing to draw into until it has a size again
    return;
  }

  uint32_t imageCount = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);
  copyable_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface_;
  info.minImageCount = imageCount;
  info.imageFormat = format_;
  info.imageColorSpace = colorSpace_;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (copyable_ ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_SRC_BIT} : VkImageUsageFlags{0});
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                          ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                          : caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
  info.presentMode = presentMode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_.get();
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &handle));
  swapchain_ = Swapchain(device, handle);  // destroys the old one (the device is idle)

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, images_.data()));

  const bool multisampled = samples_ != VK_SAMPLE_COUNT_1_BIT;
  depth_ = createImage(device, {extent, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                VK_IMAGE_ASPECT_DEPTH_BIT, samples_});
  if (multisampled) {
    multisampleColor_ = createImage(
        device, {extent, format_, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                 VK_IMAGE_ASPECT_COLOR_BIT, samples_});
  }
  for (VkImage image : images_) {
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format_;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView viewHandle = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device, &view, nullptr, &viewHandle));
    views_.emplace_back(device, viewHandle);

    framebuffers_.push_back(createColorDepthFramebuffer(device, renderPass_, extent, viewHandle, depth_.view,
                                                       multisampled ? multisampleColor_.view.get() : VK_NULL_HANDLE));
    renderFinished_.push_back(createSemaphore(device));
  }
}

AcquiredImage SwapchainTarget::acquire(VkSemaphore imageAvailable) {
  uint32_t index = 0;
  // SUBOPTIMAL: acquired, recreate after presenting; OUT_OF_DATE: nothing
  // acquired, recreate now.
  const VkResult result =
      VK_CHECK(vkAcquireNextImageKHR(*device_, swapchain_, UINT64_MAX, imageAvailable, VK_NULL_HANDLE, &index),
               VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return {};
  return {index, result == VK_SUBOPTIMAL_KHR};
}

bool SwapchainTarget::present(uint32_t index, VkSemaphore renderFinished) {
  const VkSwapchainKHR swapchain = swapchain_.get();
  VkPresentInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &renderFinished;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &index;
  // SUBOPTIMAL and OUT_OF_DATE: presented or not, recreate before the next frame.
  const VkResult result =
      VK_CHECK(vkQueuePresentKHR(device_->graphicsQueue(), &info), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR);
  return result == VK_SUCCESS;
}

}  // namespace skinview::gpu
