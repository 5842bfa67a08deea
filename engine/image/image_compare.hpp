#pragma once
// Tolerant comparison of a rendered image with a golden image.
//
// The metric (docs/golden-images.md explains it at more length):
//   * A channel "differs" when |actual - expected| > channelTolerance (0..255).
//     8/255 absorbs the rounding differences that LLVM versions and FMA
//     contraction produce in lighting, which are typically 1..3 units.
//   * Rule A, neighbourhood match (in the spirit of VK-GL-CTS's fuzzy
//     compare): a pixel of one image is "unmatched" when no pixel of the other
//     image inside the (2r+1)^2 square at the same place is within tolerance in
//     all four channels. It is checked in both directions, actual -> expected
//     and expected -> actual, because one direction alone misses a thin
//     feature that vanished (the expected line pixels are unmatched, but the
//     background that replaced them finds background next door). Rule A
//     forgives silhouette pixels whose coverage flips between rasterizer
//     versions, yet catches any isolated wrong pixel and any colour shift.
//   * Rule B, same-position budget: at most maxDifferingFraction of the pixels
//     may differ at their own position. A picture shifted by one pixel
//     satisfies rule A everywhere (every pixel finds itself one step away);
//     rule B catches it because every edge then differs.
//   * Pass: byte-identical images pass at once; otherwise the sizes must match,
//     no pixel may be unmatched and the differing fraction must stay within
//     the budget.
// All four channels, alpha included, take part. Images are compared as stored
// (no gamma, no premultiplication).
#include <cstdint>
#include <span>
#include <string>

#include "engine/image/image.hpp"

namespace skinview::image {

struct CompareThresholds {
  int channelTolerance = 8;             // a channel differs when |a - b| > this (0..255; clamped)
  int neighbourhoodRadius = 1;          // rule A search radius in pixels (>= 0; clamped)
  double maxDifferingFraction = 0.002;  // rule B: at most 0.2 % of pixels may differ at the same position
};

// Figures of one comparison. When the sizes differ, every figure below
// describes the overlapping top-left region (min width x min height) only.
struct CompareResult {
  bool sizeMismatch = false;
  bool exact = false;  // same size and byte-identical pixels
  bool pass = false;
  uint32_t width = 0;   // of the actual image
  uint32_t height = 0;  // of the actual image
  uint32_t expectedWidth = 0;
  uint32_t expectedHeight = 0;
  // Pixels whose value at the same position differs by more than the
  // tolerance in any channel: the rule B count.
  uint64_t differingPixels = 0;
  double differingFraction = 0.0;  // differingPixels / compared pixel count (0 for no pixels)
  // Rule A: positions where the actual pixel, the expected pixel or both find
  // no pixel within tolerance in the other image's neighbourhood. A position
  // counts once even when unmatched in both directions.
  uint64_t unmatchedPixels = 0;
  int maxChannelDifference = 0;         // 0..255, over all pixels and channels, same position
  double meanAbsoluteDifference = 0.0;  // 0..255, mean over all channels of all pixels, same position
  int firstDifferenceX = -1;            // first (row-major) pixel counted in differingPixels, or -1
  int firstDifferenceY = -1;

  // One line with every figure, e.g. "FAIL: 1 unmatched pixel, 1 differing
  // (0.0326 % of 3072), max channel diff 200, mean 0.0163, first at (12, 7),
  // 64x48". Fraction and mean have 3 significant digits.
  std::string summary() const;
};

// Compares `actual` against `expected` with the metric above. Cost: one pass
// over the pixels (memcmp when identical); the neighbourhood search runs only
// for pixels that differ at their own position. Images whose pixel buffer does
// not match width * height * 4 are reported as a size mismatch.
CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareThresholds& t = {});

// A picture of where the images differ, the size of `expected` (or the larger
// width and height of both when the sizes differ): rule-A-unmatched pixels
// bright red, pixels that differ only at the same position (rule B) yellow,
// everything else the expected image in gray at ~1/3 brightness so that the
// marks stand out. Positions outside the overlap of both images are red.
// Alpha is 255 everywhere.
Rgba8Image makeDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, const CompareThresholds& t = {});

// The golden metric with some pixels forgiven: `forgiven` holds one byte per
// pixel of `actual` (row-major, non-zero: forgiven), for instance the pixels
// that triangle edges pass through (edge_mask.hpp), where coverage flips
// with the last bit of a vertex position. Rules A and B apply to the pixels
// off the mask only; the figures of the whole picture are kept as a report.
struct MaskedCompareResult {
  CompareResult whole;            // compareImages over every pixel, mask ignored
  uint64_t forgivenPixels = 0;    // differing pixels (rule B) on the mask
  uint64_t differingOffMask = 0;  // differing pixels (rule B) off the mask
  uint64_t unmatchedOffMask = 0;  // rule A failures off the mask
  double differingOffMaskFraction = 0.0;  // differingOffMask / all pixels
  int firstFailureX = -1;         // first (row-major) unmatched pixel off the mask, or -1
  int firstFailureY = -1;
  bool pass = false;              // sizes match, no unmatched pixel off the mask, rule B off it
};

// Compares as above; a mask of the wrong size forgives nothing.
MaskedCompareResult compareImagesOffMask(const Rgba8Image& actual, const Rgba8Image& expected,
                                         std::span<const uint8_t> forgiven, const CompareThresholds& t = {});

// makeDiffImage with the mask shown: pixels that fail (unmatched off the
// mask) bright red, differing off the mask but matched nearby yellow,
// differing on the mask (forgiven) blue, everything else the expected image
// in dim gray.
Rgba8Image makeMaskedDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, std::span<const uint8_t> forgiven,
                               const CompareThresholds& t = {});

}  // namespace skinview::image
