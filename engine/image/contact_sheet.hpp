#pragma once
// A contact sheet: equally sized frames laid out on a grid in one picture,
// each with a short label (its time), for looking at a whole animation at once.
#include <cstdint>
#include <span>
#include <string>

#include "engine/image/image.hpp"
#include "engine/image/text_label.hpp"
#include "engine/util/result.hpp"

namespace skinview::image {

inline constexpr uint32_t kMaxContactSheetPixelsPerSide = 16384;             // pixels, width and height each
inline constexpr uint64_t kMaxContactSheetPixels = 128ull << 20;  // 128 Mpixels (512 MiB of RGBA)

struct ContactSheetStyle {
  uint32_t gap = 2;                         // pixels between cells and around the sheet
  Rgba8 gapColor = {48, 48, 52, 255};       // the gaps and border
  Rgba8 emptyColor = {0, 0, 0, 255};        // cells beyond the last given one
  Rgba8 labelColor = {255, 255, 255, 255};
  Rgba8 labelBacking = {0, 0, 0, 160};      // translucent box behind each label
  uint32_t labelScale = 0;                  // pixels per font unit; 0: labelScaleFor(cell size)
};

// The label scale for a cell: min(width / 80, height / 60) clamped to 1..4
// (2 for a 160x120 cell, 4 from 320x240 on).
uint32_t labelScaleFor(uint32_t cellWidth, uint32_t cellHeight);

// The label of a cell at `seconds`: "t=1.20 s" (two decimals).
std::string contactSheetTimeLabel(float seconds);

// Where cell `index` (row by row from the top left) starts on the sheet:
// gap + column * (cellWidth + gap), likewise for rows.
struct CellOrigin {
  uint32_t x = 0;
  uint32_t y = 0;
};
CellOrigin contactSheetCellOrigin(uint32_t index, uint32_t columns, uint32_t cellWidth, uint32_t cellHeight,
                                  uint32_t gap);

// Composes `cells` (1 .. columns * rows of them, all the same size) row by row
// into a sheet of columns * cellWidth + (columns + 1) * gap by
// rows * cellHeight + (rows + 1) * gap pixels. Cells are copied as they are
// (alpha included); cell i gets labels[i] in its bottom-left corner, drawn
// over a translucent box and clipped to the cell (an empty label draws
// nothing). `labels` is empty (no labels) or has one entry per cell.
// Errors: no cells, too many, a cell of another size or with a wrong pixel
// count (named by index), a label count that matches neither, or a sheet
// beyond kMaxContactSheetPixelsPerSide per side or kMaxContactSheetPixels (with the
// computed size).
// The sheet's size limits for cells of `cellWidth` x `cellHeight` with `gap`
// pixels around them, before any cell is rendered; the message gives the size.
Result<void> checkContactSheetSize(uint32_t columns, uint32_t rows, uint32_t cellWidth, uint32_t cellHeight,
                                   uint32_t gap = ContactSheetStyle{}.gap);

Result<Rgba8Image> composeContactSheet(std::span<const Rgba8Image> cells, uint32_t columns, uint32_t rows,
                                       std::span<const std::string> labels, const ContactSheetStyle& style = {});

}  // namespace skinview::image
