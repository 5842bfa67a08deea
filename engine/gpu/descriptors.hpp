#pragma once
// Descriptor set layouts, pools and sets, and pipeline layouts over one set:
// the resource plumbing every pipeline of the engine repeats.
#include <vulkan/vulkan.h>

#include <span>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"

namespace skinview::gpu {

DescriptorSetLayout createDescriptorSetLayout(const Device& device,
                                              std::span<const VkDescriptorSetLayoutBinding> bindings);

DescriptorPool createDescriptorPool(const Device& device, std::span<const VkDescriptorPoolSize> sizes,
                                    uint32_t maxSets);

// One set from `pool`; freed with the pool.
VkDescriptorSet allocateDescriptorSet(const Device& device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Points `binding` of `set` at the whole of `buffer` (`size` bytes).
void writeBufferDescriptor(const Device& device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize size);

// A pipeline layout with the single descriptor set layout `setLayout`.
PipelineLayout createPipelineLayout(const Device& device, VkDescriptorSetLayout setLayout);

}  // namespace skinview::gpu
