#pragma once
// The Vulkan pipeline cache on disk: one file per device and driver build,
// checked against this device before any byte of it reaches the driver.
// Ownership: the VkPipelineCache lives in gpu::PipelineCache (handles.hpp),
// the move-only owner that destroys it with vkDestroyPipelineCache.
//
// Note: Mesa 22.3's lavapipe keeps nothing in a VkPipelineCache (its data is the
// 32-byte header alone); its LLVM compiles are cached by Mesa's own shader disk
// cache instead (~/.cache/mesa_shader_cache). The file still round-trips, so a
// driver that does fill the cache gains without changes here.
#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/gpu/handles.hpp"
#include "engine/util/result.hpp"

namespace skinview::gpu {

// Files above this are refused unread (a runaway or hostile file).
inline constexpr uint64_t kMaxPipelineCacheFileBytes = uint64_t{256} << 20;

// What VkPipelineCacheHeaderVersionOne must match for data to be accepted.
struct PipelineCacheIdentity {
  uint32_t vendorID = 0;
  uint32_t deviceID = 0;
  std::array<uint8_t, VK_UUID_SIZE> pipelineCacheUUID{};
};

PipelineCacheIdentity pipelineCacheIdentity(const VkPhysicalDeviceProperties& properties);

// "pipeline-<vendorID>-<deviceID>-<pipelineCacheUUID>.bin", lower-case hex
// (vendor and device as 8 digits each): a new driver build gets a new file
// instead of overwriting the previous one's.
std::string pipelineCacheFileName(const PipelineCacheIdentity& identity);

// Checks the header of pipeline cache data (little-endian, as the spec lays it
// out): at least 32 bytes, headerSize >= 32 and within the data, headerVersion
// VK_PIPELINE_CACHE_HEADER_VERSION_ONE, then vendorID, deviceID and
// pipelineCacheUUID equal to `expected`. The error says which field differs.
Result<void> validatePipelineCacheData(std::span<const std::byte> data, const PipelineCacheIdentity& expected);

// A new pipeline cache, empty or seeded with `initialData` (which must have
// passed validatePipelineCacheData). Vulkan failures throw VulkanError.
PipelineCache createPipelineCache(VkDevice device, std::span<const std::byte> initialData = {});

// vkGetPipelineCacheData: the cache's current contents, header included.
std::vector<std::byte> pipelineCacheData(VkDevice device, VkPipelineCache cache);

// Reads and validates a cache file. Empty vector: no such file (nothing to
// load, not an error). Errors name the file and the reason it was not used
// (unreadable, over kMaxPipelineCacheFileBytes, truncated, another device).
Result<std::vector<std::byte>> readPipelineCacheFile(const std::filesystem::path& path,
                                                     const PipelineCacheIdentity& expected);

// Writes `data` to `path` atomically (writeFileAtomically), creating the folder
// when missing; leaves an identical existing file alone. `data` is validated
// first, so that nothing is written that readPipelineCacheFile would refuse.
Result<void> writePipelineCacheFile(const std::filesystem::path& path, std::span<const std::byte> data,
                                    const PipelineCacheIdentity& identity);

}  // namespace skinview::gpu
