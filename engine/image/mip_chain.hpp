#pragma once
// The mip levels of an sRGB-encoded RGBA8 texture, made on the CPU the way
// vkCmdBlitImage with VK_FILTER_LINEAR makes them from an _SRGB image: each
// level from the one above, every texel the bilinear sample of the level
// above at the texel's centre (clamped to the edge), colour averaged in
// linear light, alpha as stored. For a side that halves exactly this is the
// average of a 2x2 block.
//
// Why on the CPU: lavapipe blits through a shader that it compiles anew in
// every process, about 90 ms of a 200 ms start-up to the first picture of a
// textured model, while copying finished levels costs it next to nothing
// (gpu::uploadTextures copies them).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace skinview::image {

struct MipLevel {
  uint32_t width = 0;
  uint32_t height = 0;
  size_t offset = 0;  // bytes from the start of the chain
  size_t bytes() const { return size_t{width} * height * 4; }
};

// Level 0 (width x height) down to 1x1, each side halved and rounded down
// (never below 1): floor(log2(max(width, height))) + 1 levels, packed one
// after the other. `mipmapped` false: level 0 alone.
std::vector<MipLevel> mipLevels(uint32_t width, uint32_t height, bool mipmapped = true);

// Bytes of all of `levels`.
size_t mipChainBytes(std::span<const MipLevel> levels);

// Makes levels 1.. of `levels` from `level0` (levels[0].bytes() bytes) into
// `rest`, which holds them packed from levels[1].offset on
// (mipChainBytes(levels) - levels[0].bytes() bytes): level 0 stays where the
// caller has it, never copied.
void buildSrgbMipChain(std::span<const uint8_t> level0, std::span<uint8_t> rest, std::span<const MipLevel> levels);

// The same for one level: `dst` (dw x dh) sampled from `src` (sw x sh).
void downsampleSrgb(const uint8_t* src, uint32_t sw, uint32_t sh, uint8_t* dst, uint32_t dw, uint32_t dh);

}  // namespace skinview::image
