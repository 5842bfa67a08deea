#include "engine/image/yuv420.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#include "engine/image/yuv420_rows.hpp"

#if defined(SKINVIEW_YUV420_SSE2)
#include <immintrin.h>
#endif

namespace skinview::image {
namespace {

constexpr int kShift = 16;
constexpr int32_t kHalf = 1 << (kShift - 1);

// BT.709 luma weights.
constexpr double kR = 0.2126, kG = 0.7152, kB = 0.0722;

constexpr int32_t fixed(double v) { return static_cast<int32_t>(v * (1 << kShift) + (v < 0 ? -0.5 : 0.5)); }

// Y from bytes: 16 + 219 / 255 * (kR R + kG G + kB B).
constexpr double kLumaScale = 219.0 / 255.0;
constexpr int32_t kYr = fixed(kLumaScale * kR), kYg = fixed(kLumaScale * kG), kYb = fixed(kLumaScale * kB);
constexpr int32_t kYOffset = (16 << kShift) + kHalf;

// Cb and Cr from the sum of eight weighted bytes (two rows of [1 2 1]).
constexpr double kChromaScale = 224.0 / 255.0 / 8.0;
constexpr double kCbDen = 2.0 * (1.0 - kB), kCrDen = 2.0 * (1.0 - kR);  // 1.8556, 1.5748
constexpr int32_t kCbr = fixed(kChromaScale * -kR / kCbDen), kCbg = fixed(kChromaScale * -kG / kCbDen),
                  kCbb = fixed(kChromaScale * (1.0 - kB) / kCbDen);
constexpr int32_t kCrr = fixed(kChromaScale * (1.0 - kR) / kCrDen), kCrg = fixed(kChromaScale * -kG / kCrDen),
                  kCrb = fixed(kChromaScale * -kB / kCrDen);
constexpr int32_t kCOffset = (128 << kShift) + kHalf;

// The largest sums stay far inside int32: 219 * 2^16 for Y, 128 * 2^16 +
// 1/2 * 224 * 2^16 for chroma.
static_assert(int64_t{kYr + kYg + kYb} * 255 + kYOffset < INT32_MAX);

#if defined(SKINVIEW_YUV420_SSE2)
// The SSE2 loop sees each RGBA pixel (a 32-bit lane) as two 16-bit lanes
// twice: its even bytes (R, B) and its odd ones (G, A), one mask or shift
// each, which _mm_madd_epi16 multiplies by a signed coefficient pair and
// adds. kYg does not fit a 16-bit lane: its half does, doubled after.
constexpr int32_t kYgHalf = kYg / 2;
static_assert(kYg % 2 == 0 && kYgHalf <= INT16_MAX && kYr <= INT16_MAX && kYb <= INT16_MAX);
static_assert(-kCbr <= INT16_MAX && -kCbg <= INT16_MAX && kCbb <= INT16_MAX && kCrr <= INT16_MAX &&
              -kCrg <= INT16_MAX && -kCrb <= INT16_MAX);

// A 32-bit lane of two 16-bit lanes, `low` first.
__m128i pairs(int32_t low, int32_t high) {
  return _mm_set1_epi32(static_cast<int32_t>((static_cast<uint32_t>(low) & 0xffffu) | (static_cast<uint32_t>(high) << 16)));
}

// Four pixels' (R, B) and (G, A) lanes.
struct Lanes {
  __m128i rb, ga;
};
Lanes lanes(__m128i pixels) { return {_mm_and_si128(pixels, _mm_set1_epi32(0x00ff00ff)), _mm_srli_epi16(pixels, 8)}; }
Lanes operator+(Lanes a, Lanes b) { return {_mm_add_epi16(a.rb, b.rb), _mm_add_epi16(a.ga, b.ga)}; }

// Y of four pixels, one per 32-bit lane.
__m128i luma(Lanes p) {
  const __m128i green = _mm_slli_epi32(_mm_madd_epi16(p.ga, pairs(kYgHalf, 0)), 1);
  const __m128i sum = _mm_add_epi32(_mm_madd_epi16(p.rb, pairs(kYr, kYb)), green);
  return _mm_srai_epi32(_mm_add_epi32(sum, _mm_set1_epi32(kYOffset)), kShift);
}

// 16 values of 0..255 in four vectors of 32-bit lanes, as 16 bytes.
__m128i bytesOf(__m128i a, __m128i b, __m128i c, __m128i d) {
  return _mm_packus_epi16(_mm_packs_epi32(a, b), _mm_packs_epi32(c, d));
}

// Of eight per-pixel sums (0-3 in `first`, 4-7 in `second`) and the one of
// the pixel before them, the [1 2 1] taps of the chroma samples at pixels 0,
// 2, 4 and 6, per 16-bit lane. A lane's taps over two rows sum to at most
// 2 * 4 * 255: no carry into its neighbour.
__m128i taps(__m128i first, __m128i second, __m128i before) {
  const __m128 f = _mm_castsi128_ps(first), s = _mm_castsi128_ps(second);
  const __m128i centre = _mm_castps_si128(_mm_shuffle_ps(f, s, _MM_SHUFFLE(2, 0, 2, 0)));  // pixels 0 2 4 6
  const __m128i right = _mm_castps_si128(_mm_shuffle_ps(f, s, _MM_SHUFFLE(3, 1, 3, 1)));   // pixels 1 3 5 7
  const __m128i left = _mm_or_si128(_mm_slli_si128(right, 4), before);                     // pixels -1 1 3 5
  return _mm_add_epi16(_mm_add_epi16(left, right), _mm_add_epi16(centre, centre));
}

// One chroma plane's four samples from their taps.
__m128i chroma(Lanes taps, __m128i coefficientsRB, __m128i coefficientsGA) {
  const __m128i sum = _mm_add_epi32(_mm_madd_epi16(taps.rb, coefficientsRB), _mm_madd_epi16(taps.ga, coefficientsGA));
  return _mm_srai_epi32(_mm_add_epi32(sum, _mm_set1_epi32(kCOffset)), kShift);
}

// Pixel `x - 1` of a row as 32 bits (pixel 0 at the edge, repeated).
int32_t pixelBits(const uint8_t* row, uint32_t x) {
  int32_t p;
  std::memcpy(&p, row + size_t{x == 0 ? 0 : x - 1} * 4, 4);
  return p;
}

// Pixel `x - 1` of a row in lane 0, the rest 0.
__m128i pixelBefore(const uint8_t* row, uint32_t x) { return _mm_cvtsi32_si128(pixelBits(row, x)); }

// The AVX2 loop: the SSE2 loop's steps on two groups of 16 columns at once,
// the first in the low 128 bits of every vector, the second in the high
// ones. Every AVX2 operation used here works within each 128-bit half, so
// each half computes exactly what the SSE2 loop computes for its group.
// Compiled for AVX2 by attribute (the build targets plain x86-64) and called
// only where the CPU has it.
#define SKINVIEW_AVX2 __attribute__((target("avx2")))
namespace avx2 {

SKINVIEW_AVX2 __m256i pairs(int32_t low, int32_t high) {
  return _mm256_set1_epi32(static_cast<int32_t>((static_cast<uint32_t>(low) & 0xffffu) | (static_cast<uint32_t>(high) << 16)));
}

struct Lanes {
  __m256i rb, ga;
};
SKINVIEW_AVX2 Lanes lanes(__m256i pixels) {
  return {_mm256_and_si256(pixels, _mm256_set1_epi32(0x00ff00ff)), _mm256_srli_epi16(pixels, 8)};
}
SKINVIEW_AVX2 Lanes sum(Lanes a, Lanes b) { return {_mm256_add_epi16(a.rb, b.rb), _mm256_add_epi16(a.ga, b.ga)}; }

SKINVIEW_AVX2 __m256i luma(Lanes p) {
  const __m256i green = _mm256_slli_epi32(_mm256_madd_epi16(p.ga, pairs(kYgHalf, 0)), 1);
  const __m256i total = _mm256_add_epi32(_mm256_madd_epi16(p.rb, pairs(kYr, kYb)), green);
  return _mm256_srai_epi32(_mm256_add_epi32(total, _mm256_set1_epi32(kYOffset)), kShift);
}

SKINVIEW_AVX2 __m256i bytesOf(__m256i a, __m256i b, __m256i c, __m256i d) {
  return _mm256_packus_epi16(_mm256_packs_epi32(a, b), _mm256_packs_epi32(c, d));
}

SKINVIEW_AVX2 __m256i taps(__m256i first, __m256i second, __m256i before) {
  const __m256 f = _mm256_castsi256_ps(first), s = _mm256_castsi256_ps(second);
  const __m256i centre = _mm256_castps_si256(_mm256_shuffle_ps(f, s, _MM_SHUFFLE(2, 0, 2, 0)));
  const __m256i right = _mm256_castps_si256(_mm256_shuffle_ps(f, s, _MM_SHUFFLE(3, 1, 3, 1)));
  const __m256i left = _mm256_or_si256(_mm256_slli_si256(right, 4), before);
  return _mm256_add_epi16(_mm256_add_epi16(left, right), _mm256_add_epi16(centre, centre));
}

SKINVIEW_AVX2 __m256i chroma(Lanes taps, __m256i coefficientsRB, __m256i coefficientsGA) {
  const __m256i total =
      _mm256_add_epi32(_mm256_madd_epi16(taps.rb, coefficientsRB), _mm256_madd_epi16(taps.ga, coefficientsGA));
  return _mm256_srai_epi32(_mm256_add_epi32(total, _mm256_set1_epi32(kCOffset)), kShift);
}

// Columns x..x+31 of a row as the four vectors of the two groups: vector i
// holds pixels x+4i..x+4i+3 low and x+16+4i..x+16+4i+3 high.
SKINVIEW_AVX2 void load(const uint8_t* row, uint32_t x, __m256i (&out)[4]) {
  const auto* p = reinterpret_cast<const __m256i*>(row + size_t{x} * 4);
  const __m256i a = _mm256_loadu_si256(p), b = _mm256_loadu_si256(p + 1), c = _mm256_loadu_si256(p + 2),
                d = _mm256_loadu_si256(p + 3);
  out[0] = _mm256_permute2x128_si256(a, c, 0x20);
  out[1] = _mm256_permute2x128_si256(a, c, 0x31);
  out[2] = _mm256_permute2x128_si256(b, d, 0x20);
  out[3] = _mm256_permute2x128_si256(b, d, 0x31);
}

}  // namespace avx2
#endif

}  // namespace

namespace detail {

void yuv420RowsScalar(const uint8_t* top, const uint8_t* bottom, uint32_t from, uint32_t width, uint8_t* yTop,
                      uint8_t* yBottom, uint8_t* cb, uint8_t* cr) {
  for (uint32_t x = from; x < width; ++x) {
    const uint8_t* t = top + size_t{x} * 4;
    const uint8_t* b = bottom + size_t{x} * 4;
    yTop[x] = static_cast<uint8_t>((kYr * t[0] + kYg * t[1] + kYb * t[2] + kYOffset) >> kShift);
    yBottom[x] = static_cast<uint8_t>((kYr * b[0] + kYg * b[1] + kYb * b[2] + kYOffset) >> kShift);
  }
  for (uint32_t x = from; x < width; x += 2) {
    const uint32_t left = x == 0 ? 0 : x - 1;  // the edge repeated
    int32_t sum[3];
    for (size_t c = 0; c < 3; ++c) {
      sum[c] = top[size_t{left} * 4 + c] + 2 * top[size_t{x} * 4 + c] + top[size_t{x + 1} * 4 + c] +
               bottom[size_t{left} * 4 + c] + 2 * bottom[size_t{x} * 4 + c] + bottom[size_t{x + 1} * 4 + c];
    }
    cb[x / 2] = static_cast<uint8_t>((kCbr * sum[0] + kCbg * sum[1] + kCbb * sum[2] + kCOffset) >> kShift);
    cr[x / 2] = static_cast<uint8_t>((kCrr * sum[0] + kCrg * sum[1] + kCrb * sum[2] + kCOffset) >> kShift);
  }
}

#if defined(SKINVIEW_YUV420_SSE2)
void yuv420RowsSse2(const uint8_t* top, const uint8_t* bottom, uint32_t from, uint32_t width, uint8_t* yTop,
                    uint8_t* yBottom, uint8_t* cb, uint8_t* cr) {
  const __m128i cbRB = pairs(kCbr, kCbb), cbGA = pairs(kCbg, 0), crRB = pairs(kCrr, kCrb), crGA = pairs(kCrg, 0);
  uint32_t x = from;
  for (; x + 16 <= width; x += 16) {
    const auto* t = reinterpret_cast<const __m128i*>(top + size_t{x} * 4);
    const auto* b = reinterpret_cast<const __m128i*>(bottom + size_t{x} * 4);
    Lanes upper[4], lower[4], both[4];
    for (int i = 0; i < 4; ++i) {
      upper[i] = lanes(_mm_loadu_si128(t + i));
      lower[i] = lanes(_mm_loadu_si128(b + i));
      both[i] = upper[i] + lower[i];
    }
    _mm_storeu_si128(reinterpret_cast<__m128i*>(yTop + x),
                     bytesOf(luma(upper[0]), luma(upper[1]), luma(upper[2]), luma(upper[3])));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(yBottom + x),
                     bytesOf(luma(lower[0]), luma(lower[1]), luma(lower[2]), luma(lower[3])));
    // Chroma samples 0-3 and 4-7 of the group; the left tap of sample 0 is
    // the pixel before the group, that of sample 4 is pixel 7.
    const Lanes before = lanes(pixelBefore(top, x)) + lanes(pixelBefore(bottom, x));
    const Lanes low = {taps(both[0].rb, both[1].rb, before.rb), taps(both[0].ga, both[1].ga, before.ga)};
    const Lanes high = {taps(both[2].rb, both[3].rb, _mm_srli_si128(both[1].rb, 12)),
                        taps(both[2].ga, both[3].ga, _mm_srli_si128(both[1].ga, 12))};
    const __m128i cbs = bytesOf(chroma(low, cbRB, cbGA), chroma(high, cbRB, cbGA), chroma(low, crRB, crGA),
                                chroma(high, crRB, crGA));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(cb + x / 2), cbs);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(cr + x / 2), _mm_srli_si128(cbs, 8));
  }
  yuv420RowsScalar(top, bottom, x, width, yTop, yBottom, cb, cr);
}

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

SKINVIEW_AVX2 void yuv420RowsAvx2(const uint8_t* top, const uint8_t* bottom, uint32_t width, uint8_t* yTop,
                                  uint8_t* yBottom, uint8_t* cb, uint8_t* cr) {
  namespace v = avx2;
  const __m256i cbRB = v::pairs(kCbr, kCbb), cbGA = v::pairs(kCbg, 0), crRB = v::pairs(kCrr, kCrb), crGA = v::pairs(kCrg, 0);
  uint32_t x = 0;
  for (; x + 32 <= width; x += 32) {
    __m256i t[4], b[4];
    v::load(top, x, t);
    v::load(bottom, x, b);
    v::Lanes upper[4], lower[4], both[4];
    for (int i = 0; i < 4; ++i) {
      upper[i] = v::lanes(t[i]);
      lower[i] = v::lanes(b[i]);
      both[i] = v::sum(upper[i], lower[i]);
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(yTop + x),
                        v::bytesOf(v::luma(upper[0]), v::luma(upper[1]), v::luma(upper[2]), v::luma(upper[3])));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(yBottom + x),
                        v::bytesOf(v::luma(lower[0]), v::luma(lower[1]), v::luma(lower[2]), v::luma(lower[3])));
    // The left tap of each group's sample 0: pixel x - 1 for the first,
    // x + 15 for the second.
    const v::Lanes before =
        v::sum(v::lanes(_mm256_setr_epi32(pixelBits(top, x), 0, 0, 0, pixelBits(top, x + 16), 0, 0, 0)),
            v::lanes(_mm256_setr_epi32(pixelBits(bottom, x), 0, 0, 0, pixelBits(bottom, x + 16), 0, 0, 0)));
    const v::Lanes low = {v::taps(both[0].rb, both[1].rb, before.rb), v::taps(both[0].ga, both[1].ga, before.ga)};
    const v::Lanes high = {v::taps(both[2].rb, both[3].rb, _mm256_srli_si256(both[1].rb, 12)),
                        v::taps(both[2].ga, both[3].ga, _mm256_srli_si256(both[1].ga, 12))};
    // Per half: Cb 0-7 then Cr 0-7 of its group; as 64-bit words, Cb of both
    // groups first.
    const __m256i cbs = _mm256_permute4x64_epi64(
        v::bytesOf(v::chroma(low, cbRB, cbGA), v::chroma(high, cbRB, cbGA), v::chroma(low, crRB, crGA), v::chroma(high, crRB, crGA)),
        _MM_SHUFFLE(3, 1, 2, 0));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cb + x / 2), _mm256_castsi256_si128(cbs));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cr + x / 2), _mm256_extracti128_si256(cbs, 1));
  }
  yuv420RowsSse2(top, bottom, x, width, yTop, yBottom, cb, cr);
}
#endif

void yuv420Rows(const uint8_t* top, const uint8_t* bottom, uint32_t width, uint8_t* yTop, uint8_t* yBottom,
                uint8_t* cb, uint8_t* cr) {
#if defined(SKINVIEW_YUV420_SSE2)
  if (cpuHasAvx2()) {
    yuv420RowsAvx2(top, bottom, width, yTop, yBottom, cb, cr);
  } else {
    yuv420RowsSse2(top, bottom, 0, width, yTop, yBottom, cb, cr);
  }
#else
  yuv420RowsScalar(top, bottom, 0, width, yTop, yBottom, cb, cr);
#endif
}

}  // namespace detail

size_t yuv420Bytes(uint32_t width, uint32_t height) {
  return size_t{width} * height + 2 * (size_t{(width + 1) / 2} * ((height + 1) / 2));
}

Result<void> rgbaToYuv420(const Rgba8Image& rgba, std::span<uint8_t> out) {
  if (rgba.pixels.size() != size_t{rgba.width} * rgba.height * 4) {
    return makeError("the picture holds " + std::to_string(rgba.pixels.size()) + " bytes, not " +
                     std::to_string(rgba.width) + "x" + std::to_string(rgba.height) + "x4");
  }
  return rgbaToYuv420(viewOf(rgba), out);
}

Result<void> rgbaToYuv420(const Rgba8View& rgba, std::span<uint8_t> out) {
  const uint32_t w = rgba.width, h = rgba.height;
  if (w % 2 != 0 || h % 2 != 0) {
    return makeError("4:2:0 needs an even width and height, not " + std::to_string(w) + "x" + std::to_string(h));
  }
  if (rgba.rowBytes < size_t{w} * 4) {
    return makeError("the picture's rows are " + std::to_string(rgba.rowBytes) + " bytes apart, less than " +
                     std::to_string(w) + "x4");
  }
  if (out.size() != yuv420Bytes(w, h)) {
    return makeError("the 4:2:0 buffer holds " + std::to_string(out.size()) + " bytes, not " +
                     std::to_string(yuv420Bytes(w, h)));
  }
  uint8_t* const y = out.data();
  uint8_t* const cb = y + size_t{w} * h;
  uint8_t* const cr = cb + size_t{w / 2} * (h / 2);
  for (uint32_t row = 0; row < h; row += 2) {
    detail::yuv420Rows(rgba.row(row), rgba.row(row + 1), w, y + size_t{row} * w, y + size_t{row + 1} * w,
                       cb + size_t{row / 2} * (w / 2), cr + size_t{row / 2} * (w / 2));
  }
  return {};
}

}  // namespace skinview::image
