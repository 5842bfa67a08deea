#include "engine/image/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

namespace skinview::image {
namespace {

// Beyond this the search square covers any image Skinview renders; the cap
// keeps the coordinate arithmetic far from overflow.
constexpr int kMaxRadius = 1 << 16;

struct Limits {
  int tolerance;
  uint32_t radius;
};

Limits clampThresholds(const CompareThresholds& t) {
  return Limits{std::clamp(t.channelTolerance, 0, 255),
                static_cast<uint32_t>(std::clamp(t.neighbourhoodRadius, 0, kMaxRadius))};
}

bool validBuffer(const Rgba8Image& image) { return image.pixels.size() == image.pixelCount() * 4; }

// Width and height that can be read safely: a malformed image has none.
uint32_t usableWidth(const Rgba8Image& image) { return validBuffer(image) ? image.width : 0; }
uint32_t usableHeight(const Rgba8Image& image) { return validBuffer(image) ? image.height : 0; }

// Pixels of one image addressed inside the overlap region.
struct View {
  const uint8_t* data;
  size_t stride;  // bytes per row of the whole image
  const uint8_t* at(uint32_t x, uint32_t y) const { return data + size_t{y} * stride + size_t{x} * 4; }
};

bool withinTolerance(const uint8_t* a, const uint8_t* b, int tolerance) {
  for (int c = 0; c < 4; ++c) {
    if (std::abs(int{a[c]} - int{b[c]}) > tolerance) return false;
  }
  return true;
}

// Rule A for one pixel: does `pixel` find a pixel within tolerance in `other`
// inside the square of `radius` around (x, y), clipped to the w x h overlap?
bool matchedNearby(const uint8_t* pixel, const View& other, uint32_t x, uint32_t y, uint32_t w, uint32_t h,
                   const Limits& limits) {
  const uint32_t x0 = x > limits.radius ? x - limits.radius : 0;
  const uint32_t y0 = y > limits.radius ? y - limits.radius : 0;
  const uint32_t x1 = std::min(w - 1, x + limits.radius);
  const uint32_t y1 = std::min(h - 1, y + limits.radius);
  for (uint32_t ny = y0; ny <= y1; ++ny) {
    for (uint32_t nx = x0; nx <= x1; ++nx) {
      if (withinTolerance(pixel, other.at(nx, ny), limits.tolerance)) return true;
    }
  }
  return false;
}

// Walks the overlap of both images once, fills the same-position and rule A
// figures of `result`, and calls onDiffering(x, y, unmatched) for every pixel
// counted in differingPixels. Identical rows and pixels take a memcmp fast
// path; only differing pixels pay for the neighbourhood search, so the cost of
// a near-identical pair stays close to that of a memcmp.
template <typename OnDiffering>
void analyse(const Rgba8Image& actual, const Rgba8Image& expected, const Limits& limits, CompareResult& result,
             OnDiffering&& onDiffering) {
  const uint32_t w = std::min(usableWidth(actual), usableWidth(expected));
  const uint32_t h = std::min(usableHeight(actual), usableHeight(expected));
  const View a{actual.pixels.data(), size_t{actual.width} * 4};
  const View e{expected.pixels.data(), size_t{expected.width} * 4};

  uint64_t absoluteSum = 0;
  int maxDifference = 0;
  uint64_t differing = 0;
  uint64_t unmatched = 0;
  for (uint32_t y = 0; y < h; ++y) {
    if (w == 0 || std::memcmp(a.at(0, y), e.at(0, y), size_t{w} * 4) == 0) continue;
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t* pa = a.at(x, y);
      const uint8_t* pe = e.at(x, y);
      if (std::memcmp(pa, pe, 4) == 0) continue;
      int pixelMax = 0;
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(int{pa[c]} - int{pe[c]});
        absoluteSum += static_cast<uint64_t>(d);
        pixelMax = std::max(pixelMax, d);
      }
      maxDifference = std::max(maxDifference, pixelMax);
      if (pixelMax <= limits.tolerance) continue;

      if (differing == 0) {
        result.firstDifferenceX = static_cast<int>(x);
        result.firstDifferenceY = static_cast<int>(y);
      }
      ++differing;
      const bool isUnmatched =
          !matchedNearby(pa, e, x, y, w, h, limits) || !matchedNearby(pe, a, x, y, w, h, limits);
      if (isUnmatched) ++unmatched;
      onDiffering(x, y, isUnmatched);
    }
  }

  const uint64_t pixels = uint64_t{w} * h;
  result.differingPixels = differing;
  result.unmatchedPixels = unmatched;
  result.maxChannelDifference = maxDifference;
  result.differingFraction = pixels == 0 ? 0.0 : static_cast<double>(differing) / static_cast<double>(pixels);
  result.meanAbsoluteDifference =
      pixels == 0 ? 0.0 : static_cast<double>(absoluteSum) / (static_cast<double>(pixels) * 4.0);
}

const char* plural(uint64_t n) { return n == 1 ? "" : "s"; }

}  // namespace

std::string CompareResult::summary() const {
  if (exact) return fmt::format("PASS (exact): {}x{}, identical", width, height);
  std::string line = pass ? "PASS: " : "FAIL: ";
  uint64_t compared = uint64_t{width} * height;
  if (sizeMismatch) {
    const uint32_t w = std::min(width, expectedWidth);
    const uint32_t h = std::min(height, expectedHeight);
    compared = uint64_t{w} * h;
    line += fmt::format("size mismatch, actual {}x{}, expected {}x{}; over the {}x{} overlap: ", width, height,
                        expectedWidth, expectedHeight, w, h);
  }
  line += fmt::format("{} unmatched pixel{}, {} differing ({:.3g} % of {}), max channel diff {}, mean {:.3g}",
                      unmatchedPixels, plural(unmatchedPixels), differingPixels, differingFraction * 100.0, compared,
                      maxChannelDifference, meanAbsoluteDifference);
  if (firstDifferenceX >= 0) line += fmt::format(", first at ({}, {})", firstDifferenceX, firstDifferenceY);
  if (!sizeMismatch) line += fmt::format(", {}x{}", width, height);
  return line;
}

namespace {

// The sizes of a comparison, and whether it is over at once: byte-identical
// images of one size pass (exact).
CompareResult startComparison(const Rgba8Image& actual, const Rgba8Image& expected) {
  CompareResult result;
  result.width = actual.width;
  result.height = actual.height;
  result.expectedWidth = expected.width;
  result.expectedHeight = expected.height;
  result.sizeMismatch = actual.width != expected.width || actual.height != expected.height ||
                        !validBuffer(actual) || !validBuffer(expected);
  result.exact = !result.sizeMismatch && actual.pixels == expected.pixels;
  result.pass = result.exact;
  return result;
}

}  // namespace

CompareResult compareImages(const Rgba8Image& actual, const Rgba8Image& expected, const CompareThresholds& t) {
  CompareResult result = startComparison(actual, expected);
  if (result.exact) return result;
  analyse(actual, expected, clampThresholds(t), result, [](uint32_t, uint32_t, bool) {});
  result.pass = !result.sizeMismatch && result.unmatchedPixels == 0 &&
                result.differingFraction <= t.maxDifferingFraction;
  return result;
}

namespace {

// The background of a diff picture: the expected image as dim gray where both
// images have pixels, red where only one (or neither) has.
Rgba8Image diffBackground(const Rgba8Image& actual, const Rgba8Image& expected) {
  constexpr uint8_t kRed[4] = {255, 0, 0, 255};
  const bool sameSize = actual.width == expected.width && actual.height == expected.height;
  Rgba8Image diff(sameSize ? expected.width : std::max(actual.width, expected.width),
                  sameSize ? expected.height : std::max(actual.height, expected.height));
  const uint32_t w = std::min(usableWidth(actual), usableWidth(expected));
  const uint32_t h = std::min(usableHeight(actual), usableHeight(expected));
  for (uint32_t y = 0; y < diff.height; ++y) {
    for (uint32_t x = 0; x < diff.width; ++x) {
      uint8_t* out = diff.at(x, y);
      if (x >= w || y >= h) {
        std::memcpy(out, kRed, 4);
        continue;
      }
      const uint8_t* in = expected.at(x, y);
      // Rec. 709 luma in 1/256 units (54 + 183 + 19 = 256), then a third.
      const unsigned luma = (54u * in[0] + 183u * in[1] + 19u * in[2]) >> 8;
      const auto gray = static_cast<uint8_t>(luma / 3);
      out[0] = gray;
      out[1] = gray;
      out[2] = gray;
      out[3] = 255;
    }
  }
  return diff;
}

bool maskFits(const Rgba8Image& actual, std::span<const uint8_t> forgiven) {
  return forgiven.size() == actual.pixelCount();
}

}  // namespace

Rgba8Image makeDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, const CompareThresholds& t) {
  constexpr uint8_t kRed[4] = {255, 0, 0, 255};
  constexpr uint8_t kYellow[4] = {255, 255, 0, 255};
  Rgba8Image diff = diffBackground(actual, expected);
  CompareResult ignored;
  analyse(actual, expected, clampThresholds(t), ignored, [&](uint32_t x, uint32_t y, bool unmatched) {
    std::memcpy(diff.at(x, y), unmatched ? kRed : kYellow, 4);
  });
  return diff;
}

MaskedCompareResult compareImagesOffMask(const Rgba8Image& actual, const Rgba8Image& expected,
                                         std::span<const uint8_t> forgiven, const CompareThresholds& t) {
  MaskedCompareResult r;
  r.whole = startComparison(actual, expected);
  r.pass = r.whole.exact;
  if (r.whole.exact) return r;
  const bool useMask = maskFits(actual, forgiven);
  analyse(actual, expected, clampThresholds(t), r.whole, [&](uint32_t x, uint32_t y, bool unmatched) {
    if (useMask && forgiven[size_t{y} * actual.width + x] != 0) {
      ++r.forgivenPixels;
      return;
    }
    ++r.differingOffMask;
    if (unmatched) {
      if (r.unmatchedOffMask == 0) {
        r.firstFailureX = static_cast<int>(x);
        r.firstFailureY = static_cast<int>(y);
      }
      ++r.unmatchedOffMask;
    }
  });
  r.whole.pass = !r.whole.sizeMismatch && r.whole.unmatchedPixels == 0 &&
                 r.whole.differingFraction <= t.maxDifferingFraction;
  const uint64_t pixels = uint64_t{actual.width} * actual.height;
  r.differingOffMaskFraction = pixels == 0 ? 0.0 : static_cast<double>(r.differingOffMask) / static_cast<double>(pixels);
  r.pass = !r.whole.sizeMismatch && r.unmatchedOffMask == 0 && r.differingOffMaskFraction <= t.maxDifferingFraction;
  return r;
}

Rgba8Image makeMaskedDiffImage(const Rgba8Image& actual, const Rgba8Image& expected, std::span<const uint8_t> forgiven,
                               const CompareThresholds& t) {
  constexpr uint8_t kRed[4] = {255, 0, 0, 255};
  constexpr uint8_t kYellow[4] = {255, 255, 0, 255};
  constexpr uint8_t kBlue[4] = {64, 128, 255, 255};
  Rgba8Image diff = diffBackground(actual, expected);
  const bool useMask = maskFits(actual, forgiven);
  CompareResult ignored;
  analyse(actual, expected, clampThresholds(t), ignored, [&](uint32_t x, uint32_t y, bool unmatched) {
    const bool onMask = useMask && forgiven[size_t{y} * actual.width + x] != 0;
    std::memcpy(diff.at(x, y), onMask ? kBlue : unmatched ? kRed : kYellow, 4);
  });
  return diff;
}

}  // namespace skinview::image
