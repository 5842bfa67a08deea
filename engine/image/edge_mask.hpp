#pragma once
// Where a rendered picture's coverage may flip when its vertices move by a
// tiny fraction of a pixel: the pixels that triangle edges pass through,
// grown by a radius. A pixel's sample point changes sides only when an edge
// passes within that distance of it, so every pixel whose colour can change
// for this reason lies on the mask (`skinview compare` forgives the picture
// differences there, docs/gpu-skinning.md). No Vulkan here.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace skinview::image {

// One byte per pixel, row-major, top row first: 1 on the mask, 0 off it.
struct PixelMask {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> bits;

  bool at(uint32_t x, uint32_t y) const { return bits[size_t{y} * width + x] != 0; }
  size_t count() const;
};

// The edges of a triangle list, each once, for masks of many frames of one
// mesh: ends[e] are its vertices (the lower index first), and
// opposite[firstOpposite[e] .. firstOpposite[e + 1]) the third vertex of every
// triangle it belongs to (two on a closed manifold mesh, one on a border).
// Triangles left over by a count not a multiple of 3 are ignored.
struct TriangleEdges {
  std::vector<std::array<uint32_t, 2>> ends;
  std::vector<uint32_t> firstOpposite;  // ends.size() + 1 entries
  std::vector<uint32_t> opposite;
};
TriangleEdges collectTriangleEdges(std::span<const uint32_t> indices);

// The mask of the edges of the triangle list `indices` over vertices at
// `screen` (x right, y down in pixels; z unused), every pixel a segment
// touches, grown by `radius` pixels (a square). A triangle with a vertex out
// of range, not finite, or whose `usable` entry is 0 (when `usable` is not
// empty) adds nothing. Cost: linear in the edges' length in pixels (segments
// are clipped to the image first; an edge two triangles share is drawn once)
// plus one pass over the pixels.
PixelMask triangleEdgeMask(uint32_t width, uint32_t height, std::span<const glm::dvec3> screen,
                           std::span<const uint8_t> usable, std::span<const uint32_t> indices, uint32_t radius);

// The same mask for edges collected once (collectTriangleEdges of the same
// indices), into `out`, whose storage is reused: a loop over frames allocates
// nothing here.
void triangleEdgeMaskInto(PixelMask& out, uint32_t width, uint32_t height, std::span<const glm::dvec3> screen,
                          std::span<const uint8_t> usable, const TriangleEdges& edges, uint32_t radius);

}  // namespace skinview::image
