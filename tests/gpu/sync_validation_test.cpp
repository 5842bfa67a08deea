// Synchronization validation is on whenever validation is: a deliberate
// hazard (a copy reading a buffer that the previous copy wrote, with no
// barrier between them) is reported, and the same work with the barrier is
// not. Every other GPU test runs with it on, so a missing barrier anywhere
// in the engine fails its test.
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "engine/gpu/commands.hpp"
#include "engine/gpu/device.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"

using namespace skinview;

namespace {

struct Recorded {
  std::atomic<int> hazards{0};
  std::atomic<int> others{0};
};

// Copies a -> b, then b -> c, with or without a transfer barrier on b.
int hazardsOfTwoCopies(bool barrier) {
  Recorded recorded;
  gpu::GpuContextOptions options;
  options.instance.validation = true;
  options.instance.onValidationMessage = [&recorded](const gpu::ValidationMessage& m) {
    if (m.idName.find("SYNC-HAZARD") != std::string::npos) {
      ++recorded.hazards;
    } else {
      ++recorded.others;
    }
  };
  Result<gpu::GpuContext> context = gpu::createGpuContext(options);
  EXPECT_TRUE(context) << context.error();
  if (!context) return -1;
  const gpu::Device& device = context->device;
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  gpu::BufferResource a = gpu::createBuffer(device, 256, usage, gpu::MemoryUse::HostVisible);
  gpu::BufferResource b = gpu::createBuffer(device, 256, usage, gpu::MemoryUse::HostVisible);
  gpu::BufferResource c = gpu::createBuffer(device, 256, usage, gpu::MemoryUse::HostVisible);
  gpu::CommandPool pool = gpu::createCommandPool(device);
  VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, pool);
  gpu::Fence fence = gpu::createFence(device);
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  vkBeginCommandBuffer(cmd, &begin);
  const VkBufferCopy region{0, 0, 256};
  vkCmdCopyBuffer(cmd, a.buffer, b.buffer, 1, &region);
  if (barrier) {
    VkMemoryBarrier written{};
    written.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    written.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    written.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &written, 0,
                         nullptr, 0, nullptr);
  }
  vkCmdCopyBuffer(cmd, b.buffer, c.buffer, 1, &region);
  vkEndCommandBuffer(cmd);
  gpu::submitAndWait(device, cmd, fence);
  EXPECT_EQ(recorded.others.load(), 0) << "only the hazard is expected";
  return recorded.hazards.load();
}

}  // namespace

TEST(SynchronizationValidation, ReportsAReadAfterWriteWithoutABarrier) { EXPECT_GE(hazardsOfTwoCopies(false), 1); }

TEST(SynchronizationValidation, IsQuietWithTheBarrier) { EXPECT_EQ(hazardsOfTwoCopies(true), 0); }
