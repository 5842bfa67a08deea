#include "engine/gpu/pipeline_cache.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/util/cache_dir.hpp"
#include "engine/util/cache_file.hpp"
#include "engine/util/sha256.hpp"

namespace skinview::gpu {
namespace {

// VkPipelineCacheHeaderVersionOne: five fields, 16 + 4 * 4 bytes, no padding.
constexpr size_t kHeaderBytes = 32;
static_assert(sizeof(VkPipelineCacheHeaderVersionOne) == kHeaderBytes);

// The header is little-endian whatever the host's byte order (Vulkan spec,
// "Pipeline Cache Header").
uint32_t readLittleEndian32(std::span<const std::byte> data, size_t offset) {
  uint32_t value = 0;
  for (size_t i = 0; i < 4; ++i) value |= std::to_integer<uint32_t>(data[offset + i]) << (8 * i);
  return value;
}

std::string hex32(uint32_t value) {
  const std::array<uint8_t, 4> bytes = {static_cast<uint8_t>(value >> 24), static_cast<uint8_t>(value >> 16),
                                        static_cast<uint8_t>(value >> 8), static_cast<uint8_t>(value)};
  return toHex(bytes);
}

}  // namespace

PipelineCacheIdentity pipelineCacheIdentity(const VkPhysicalDeviceProperties& properties) {
  PipelineCacheIdentity identity;
  identity.vendorID = properties.vendorID;
  identity.deviceID = properties.deviceID;
  std::copy(std::begin(properties.pipelineCacheUUID), std::end(properties.pipelineCacheUUID),
            identity.pipelineCacheUUID.begin());
  return identity;
}

std::string pipelineCacheFileName(const PipelineCacheIdentity& identity) {
  return "pipeline-" + hex32(identity.vendorID) + "-" + hex32(identity.deviceID) + "-" +
         toHex(identity.pipelineCacheUUID) + ".bin";
}

Result<void> validatePipelineCacheData(std::span<const std::byte> data, const PipelineCacheIdentity& expected) {
  if (data.size() < kHeaderBytes) {
    return makeError(std::to_string(data.size()) + " bytes, shorter than the 32-byte pipeline cache header");
  }
  const uint32_t headerSize = readLittleEndian32(data, 0);
  const uint32_t headerVersion = readLittleEndian32(data, 4);
  const uint32_t vendorID = readLittleEndian32(data, 8);
  const uint32_t deviceID = readLittleEndian32(data, 12);
  if (headerSize < kHeaderBytes || headerSize > data.size()) {
    return makeError("header size " + std::to_string(headerSize) + " is not within 32.." + std::to_string(data.size()));
  }
  if (headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) {
    return makeError("header version " + std::to_string(headerVersion) + ", not VK_PIPELINE_CACHE_HEADER_VERSION_ONE");
  }
  if (vendorID != expected.vendorID) {
    return makeError("vendor ID 0x" + hex32(vendorID) + ", not this device's 0x" + hex32(expected.vendorID));
  }
  if (deviceID != expected.deviceID) {
    return makeError("device ID 0x" + hex32(deviceID) + ", not this device's 0x" + hex32(expected.deviceID));
  }
  std::array<uint8_t, VK_UUID_SIZE> uuid{};
  std::memcpy(uuid.data(), data.data() + 16, VK_UUID_SIZE);
  if (uuid != expected.pipelineCacheUUID) {
    return makeError("pipeline cache UUID " + toHex(uuid) + ", not this driver's " +
                     toHex(expected.pipelineCacheUUID) + " (another driver version?)");
  }
  return {};
}

PipelineCache createPipelineCache(VkDevice device, std::span<const std::byte> initialData) {
  VkPipelineCacheCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO;
  info.initialDataSize = initialData.size();
  info.pInitialData = initialData.empty() ? nullptr : initialData.data();
  VkPipelineCache cache = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineCache(device, &info, nullptr, &cache));
  return PipelineCache(device, cache);
}

std::vector<std::byte> pipelineCacheData(VkDevice device, VkPipelineCache cache) {
  // The size may grow between the two calls when another thread adds a
  // pipeline; VK_INCOMPLETE then means "ask again".
  for (;;) {
    size_t size = 0;
    VK_CHECK(vkGetPipelineCacheData(device, cache, &size, nullptr));
    std::vector<std::byte> data(size);
    if (size == 0) return data;
    const VkResult result = VK_CHECK(vkGetPipelineCacheData(device, cache, &size, data.data()), VK_INCOMPLETE);
    if (result == VK_SUCCESS) {
      data.resize(size);
      return data;
    }
  }
}

Result<std::vector<std::byte>> readPipelineCacheFile(const std::filesystem::path& path,
                                                     const PipelineCacheIdentity& expected) {
  Result<std::optional<std::vector<std::byte>>> file = readCacheFile(path, kMaxPipelineCacheFileBytes);
  if (!file) return file.failure();
  if (!file->has_value()) return std::vector<std::byte>();
  if (Result<void> valid = validatePipelineCacheData(**file, expected); !valid) {
    return makeError(path.string() + ": not this device's pipeline cache: " + valid.error());
  }
  return std::move(**file);
}

Result<void> writePipelineCacheFile(const std::filesystem::path& path, std::span<const std::byte> data,
                                    const PipelineCacheIdentity& identity) {
  if (Result<void> valid = validatePipelineCacheData(data, identity); !valid) {
    return makeError(path.string() + ": the driver's pipeline cache data was not written: " + valid.error());
  }
  if (data.size() > kMaxPipelineCacheFileBytes) {
    return makeError(path.string() + ": pipeline cache data of " + std::to_string(data.size()) +
                     " bytes is over the file limit; not written");
  }
  if (Result<void> folder = createCacheFolder(path.parent_path()); !folder) return folder;
  // Unchanged (the usual case on lavapipe, whose data is the header alone): no
  // rewrite, so concurrent runs do not churn the folder.
  Result<std::optional<std::vector<std::byte>>> existing = readCacheFile(path, data.size());
  if (existing && existing->has_value() && std::ranges::equal(**existing, data)) return {};
  return writeFileAtomically(path, data);
}

}  // namespace skinview::gpu
