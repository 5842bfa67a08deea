#pragma once
// MaterialBindings: the GPU side of a scene::MaterialLibrary as the lit
// renderers bind it (MeshRenderer, VsSkinRenderer; docs/rendering.md). It owns
// the uploaded textures, one VkSampler per distinct sampler state, the set-1
// layout (combined image samplers for the fragment stage: binding 0 the base
// colour texture, binding 1 the emissive one), the pool and
// one set-1 descriptor set per library material plus one for draws without a
// material (a 1x1 white texture), and the shared::MaterialConstants each of
// those draws pushes. What a material-less draw looks like is the caller's:
// it passes those constants to create.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/scene/material.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"
#include "shaders/shared/material_constants.h"

namespace skinview::render {

// The Vulkan sampler state for a glTF sampler: filters, mip mode (none when
// mipmapFilter is nullopt), wrap S -> U and T -> V.
gpu::SamplerDesc samplerDesc(const scene::TextureSampler& sampler);

// Every texture of `library` holds width * height * 4 bytes of pixels; the
// error names the first that does not (one whose pixels were released after
// an upload, scene::withoutTexturePixels, among them). The renderers check it
// before MaterialBindings::create, which would throw.
Result<void> checkTexturePixels(const scene::MaterialLibrary& library);

class MaterialBindings {
 public:
  MaterialBindings() = default;  // empty; usable once assigned from create()

  // Uploads every texture of `library` (once each, plus the white one, waited
  // for; gpu::uploadTextures, with their mip chains made on `pool` when
  // given) and writes the descriptor sets.
  // `library` must be consistent: every texture a material names is one
  // of its textures (the renderers check that first, with their own
  // messages). `defaultLook` is what constants(nullopt) returns. Throws
  // std::invalid_argument naming a texture of the wrong size or byte count
  // (gpu::uploadTextures), gpu::VulkanError on a failed Vulkan call.
  static MaterialBindings create(const gpu::Device& device, const scene::MaterialLibrary& library,
                                 const shared::MaterialConstants& defaultLook, WorkerPool* pool = nullptr);

  // The set-1 layout every descriptorSet() was allocated with.
  VkDescriptorSetLayout setLayout() const { return setLayout_; }

  // A pipeline layout of set 0 `set0Layout` (the caller's), set 1 setLayout()
  // and the MaterialConstants fragment push-constant range at offset 0: the
  // interface of mesh.frag and fixed_function.frag. It does not reference
  // this object after the call.
  gpu::PipelineLayout createPipelineLayout(const gpu::Device& device, VkDescriptorSetLayout set0Layout) const;

  // The set 1 of a draw with `material` (an index into the library; nullopt
  // for the default look). Freed with this object, so it must outlive every
  // command buffer that binds the set.
  VkDescriptorSet descriptorSet(std::optional<uint32_t> material) const;

  // The push constants of a draw with `material`: the material's factor and
  // texture flag, or for nullopt the defaultLook given to create.
  const shared::MaterialConstants& constants(std::optional<uint32_t> material) const;

  // Things done differently from what the library asked (a mip chain the
  // device cannot blit), one line each. Empty normally.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct SamplerEntry {
    gpu::SamplerDesc desc;
    gpu::Sampler sampler;
  };
  // The sampler for `desc`, made on first use; few enough for a linear search.
  VkSampler samplerFor(const gpu::Device& device, const gpu::SamplerDesc& desc);

  // Members in creation order: destroyed in reverse, the pool (and with it
  // the sets) before the layout, samplers and textures the sets point at.
  std::vector<gpu::TextureImage> textures_;  // the library's, in library order, then the white one last
  std::vector<SamplerEntry> samplers_;       // one per distinct SamplerDesc
  gpu::DescriptorSetLayout setLayout_;
  gpu::DescriptorPool pool_;
  // Index m for library material m, the last for the default look; the sets
  // are freed with pool_.
  std::vector<VkDescriptorSet> sets_;
  std::vector<shared::MaterialConstants> constants_;
  std::vector<std::string> notes_;
};

}  // namespace skinview::render
