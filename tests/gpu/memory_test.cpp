#include <gtest/gtest.h>

#include <cstring>

#include "engine/gpu/memory.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview::gpu;

TEST(FindMemoryType, HonoursTypeBitsRequiredAndPreferredFlags) {
  VkPhysicalDeviceMemoryProperties memory{};
  memory.memoryTypeCount = 3;
  memory.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  memory.memoryTypes[1].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  memory.memoryTypes[2].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                        VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  EXPECT_EQ(findMemoryType(memory, 0b111, host, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 2u);
  EXPECT_EQ(findMemoryType(memory, 0b011, host, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 1u) << "falls back";
  EXPECT_EQ(findMemoryType(memory, 0b001, host), std::nullopt);
  EXPECT_EQ(findMemoryType(memory, 0b111, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 0u);
  EXPECT_EQ(findMemoryType(memory, 0, 0), std::nullopt);
}

TEST(CreateBuffer, HostVisibleBufferIsMappedAndWritable) {
  SKINVIEW_REQUIRE_GPU(ctx);
  BufferResource b = createBuffer(ctx->device, 4096, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::HostVisible);
  ASSERT_NE(b.mapped, nullptr);
  EXPECT_EQ(b.size, 4096u);
  std::memset(b.mapped, 0xab, 4096);
  EXPECT_EQ(static_cast<unsigned char*>(b.mapped)[4095], 0xab);
}

TEST(CreateImage, MakesAnImageWithAView) {
  SKINVIEW_REQUIRE_GPU(ctx);
  ImageResource image = createImage(ctx->device, {{16, 8}, VK_FORMAT_R8G8B8A8_UNORM,
                                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                                                  VK_SAMPLE_COUNT_1_BIT});
  EXPECT_TRUE(image.image);
  EXPECT_TRUE(image.view);
  EXPECT_EQ(image.extent.width, 16u);
}

TEST(CreateHostReadImage, LavapipeMakesALinearMappedImageWithItsRowPitch) {
  SKINVIEW_REQUIRE_GPU(ctx);
  for (VkExtent2D size : {VkExtent2D{1, 1}, VkExtent2D{3, 5}, VkExtent2D{1280, 720}}) {
    std::optional<ImageResource> image = createHostReadImage(
        ctx->device, {size, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                      VK_SAMPLE_COUNT_1_BIT});
    ASSERT_TRUE(image) << size.width << "x" << size.height;
    EXPECT_TRUE(image->image);
    EXPECT_TRUE(image->view);
    EXPECT_NE(image->mapped, nullptr);
    EXPECT_GE(image->rowPitch, VkDeviceSize{size.width} * 4);
  }
}

TEST(CreateHostReadImage, RefusesWhatALinearImageCannotBe) {
  SKINVIEW_REQUIRE_GPU(ctx);
  // Multisampled: linear images are single-sample.
  EXPECT_FALSE(createHostReadImage(ctx->device, {{16, 16}, VK_FORMAT_R8G8B8A8_UNORM,
                                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                                                 VK_SAMPLE_COUNT_4_BIT}));
  // Above the device's largest image: refused before vkCreateImage.
  EXPECT_FALSE(createHostReadImage(ctx->device, {{1u << 20, 1}, VK_FORMAT_R8G8B8A8_UNORM,
                                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                                                 VK_SAMPLE_COUNT_1_BIT}));
}

TEST(OwnedHandle, MoveTransfersOwnershipAndResetDestroysOnce) {
  SKINVIEW_REQUIRE_GPU(ctx);
  BufferResource a = createBuffer(ctx->device, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
  VkBuffer raw = a.buffer;
  Buffer moved = std::move(a.buffer);
  EXPECT_FALSE(a.buffer);  // NOLINT(bugprone-use-after-move): the moved-from state is the contract
  EXPECT_EQ(moved.get(), raw);
  moved.reset();
  EXPECT_FALSE(moved);
  moved.reset();  // a second reset is a no-op; validation would flag a double destroy
}
