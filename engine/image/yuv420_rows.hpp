#pragma once
// Internal to engine/image (and its tests and benchmarks): the loops behind
// rgbaToYuv420, one row pair at a time. All compute the same integers
// (yuv420.hpp's fixed-point formula), so their bytes are equal; the SSE2 one
// does columns in groups of 16 and leaves the rest to the scalar one, the
// AVX2 one two such groups at a time.
#include <cstdint>

#if (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
#define SKINVIEW_YUV420_SSE2 1
#endif

namespace skinview::image::detail {

// One row pair, RGBA `top` and `bottom` (width pixels each), into Y rows
// `yTop` and `yBottom` (width bytes) and Cb and Cr (width / 2 bytes), from
// column `from` (even) on; `width` is even.
void yuv420RowsScalar(const uint8_t* top, const uint8_t* bottom, uint32_t from, uint32_t width, uint8_t* yTop,
                      uint8_t* yBottom, uint8_t* cb, uint8_t* cr);

#if defined(SKINVIEW_YUV420_SSE2)
// The same from column `from` (even) on, 16 columns at a time, the rest by
// the scalar loop.
void yuv420RowsSse2(const uint8_t* top, const uint8_t* bottom, uint32_t from, uint32_t width, uint8_t* yTop,
                    uint8_t* yBottom, uint8_t* cb, uint8_t* cr);

// Whether this CPU runs AVX2 (asked once).
bool cpuHasAvx2();

// The same, every column: 32 at a time, the rest by the SSE2 loop. Only
// where cpuHasAvx2().
void yuv420RowsAvx2(const uint8_t* top, const uint8_t* bottom, uint32_t width, uint8_t* yTop, uint8_t* yBottom,
                    uint8_t* cb, uint8_t* cr);
#endif

// The one rgbaToYuv420 uses: AVX2 where the CPU has it, else SSE2 where it
// is compiled in, else the scalar loop.
void yuv420Rows(const uint8_t* top, const uint8_t* bottom, uint32_t width, uint8_t* yTop, uint8_t* yBottom,
                uint8_t* cb, uint8_t* cr);

}  // namespace skinview::image::detail
