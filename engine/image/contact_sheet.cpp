#include "engine/image/contact_sheet.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

namespace skinview::image {
namespace {

void fill(Rgba8Image& image, const Rgba8& color) {
  for (size_t i = 0; i < image.pixels.size(); i += 4) std::memcpy(image.pixels.data() + i, color.data(), 4);
}

// Copies `cell` onto `sheet` with its top-left at (x, y); it fits by construction.
void blit(Rgba8Image& sheet, const Rgba8Image& cell, uint32_t x, uint32_t y) {
  for (uint32_t row = 0; row < cell.height; ++row) {
    std::memcpy(sheet.at(x, y + row), cell.at(0, row), size_t{cell.width} * 4);
  }
}

// The label in the bottom-left corner of a cell, one scale unit from its edges.
void label(Rgba8Image& cell, const std::string& text, const ContactSheetStyle& style) {
  TextStyle ts;
  ts.color = style.labelColor;
  ts.backing = style.labelBacking;
  ts.scale = style.labelScale ? style.labelScale : labelScaleFor(cell.width, cell.height);
  // Smaller until it fits the cell's width, but never below 1 (then clipped).
  while (ts.scale > 1 && measureText(text, ts).width + 2 * ts.scale > cell.width) --ts.scale;
  const TextBox box = measureText(text, ts);
  const int64_t y = int64_t{cell.height} - box.height - ts.scale;
  drawText(cell, static_cast<int32_t>(ts.scale), static_cast<int32_t>(y), text, ts);
}

}  // namespace

std::string contactSheetTimeLabel(float seconds) { return fmt::format("t={:.2f} s", seconds); }

uint32_t labelScaleFor(uint32_t cellWidth, uint32_t cellHeight) {
  return std::clamp(std::min(cellWidth / 80, cellHeight / 60), 1u, 4u);
}

CellOrigin contactSheetCellOrigin(uint32_t index, uint32_t columns, uint32_t cellWidth, uint32_t cellHeight,
                                  uint32_t gap) {
  const uint32_t column = index % columns, row = index / columns;
  return {gap + column * (cellWidth + gap), gap + row * (cellHeight + gap)};
}

Result<void> checkContactSheetSize(uint32_t columns, uint32_t rows, uint32_t cellWidth, uint32_t cellHeight,
                                   uint32_t gap) {
  const uint64_t width = uint64_t{columns} * cellWidth + (uint64_t{columns} + 1) * gap;
  const uint64_t height = uint64_t{rows} * cellHeight + (uint64_t{rows} + 1) * gap;
  if (width > kMaxContactSheetPixelsPerSide || height > kMaxContactSheetPixelsPerSide ||
      width * height > kMaxContactSheetPixels) {
    return makeError(fmt::format(
        "contact sheet {}x{} of {}x{} cells would be {}x{} pixels: at most {} per side and {} Mpixels; use fewer "
        "or smaller cells",
        columns, rows, cellWidth, cellHeight, width, height, kMaxContactSheetPixelsPerSide,
        kMaxContactSheetPixels >> 20));
  }
  return {};
}

Result<Rgba8Image> composeContactSheet(std::span<const Rgba8Image> cells, uint32_t columns, uint32_t rows,
                                       std::span<const std::string> labels, const ContactSheetStyle& style) {
  if (columns < 1 || rows < 1) return makeError(fmt::format("contact sheet {}x{}: needs at least 1x1", columns, rows));
  const uint64_t capacity = uint64_t{columns} * rows;
  if (cells.empty()) return makeError(fmt::format("contact sheet {}x{}: no cells to compose", columns, rows));
  if (cells.size() > capacity) {
    return makeError(fmt::format("contact sheet {}x{} has room for {} cells, not {}", columns, rows, capacity,
                                 cells.size()));
  }
  if (!labels.empty() && labels.size() != cells.size()) {
    return makeError(fmt::format("contact sheet: {} labels for {} cells (give one per cell, or none)", labels.size(),
                                 cells.size()));
  }
  const uint32_t cw = cells[0].width, ch = cells[0].height;
  for (size_t i = 0; i < cells.size(); ++i) {
    const Rgba8Image& c = cells[i];
    if (c.width == 0 || c.height == 0 || c.pixels.size() != c.pixelCount() * 4) {
      return makeError(fmt::format("contact sheet cell {} ({}x{}) has {} bytes of pixels, not width * height * 4", i,
                                   c.width, c.height, c.pixels.size()));
    }
    if (c.width != cw || c.height != ch) {
      return makeError(fmt::format("contact sheet cell {} is {}x{} but cell 0 is {}x{}: cells must be the same size", i,
                                   c.width, c.height, cw, ch));
    }
  }
  if (Result<void> size = checkContactSheetSize(columns, rows, cw, ch, style.gap); !size) return size.failure();
  const uint64_t width = uint64_t{columns} * cw + (uint64_t{columns} + 1) * style.gap;
  const uint64_t height = uint64_t{rows} * ch + (uint64_t{rows} + 1) * style.gap;

  Rgba8Image sheet(static_cast<uint32_t>(width), static_cast<uint32_t>(height));
  fill(sheet, style.gapColor);
  Rgba8Image empty(cw, ch);
  fill(empty, style.emptyColor);
  for (uint32_t i = 0; i < capacity; ++i) {
    const CellOrigin at = contactSheetCellOrigin(i, columns, cw, ch, style.gap);
    if (i >= cells.size()) {
      blit(sheet, empty, at.x, at.y);
    } else if (labels.empty() || labels[i].empty()) {
      blit(sheet, cells[i], at.x, at.y);
    } else {
      Rgba8Image labelled = cells[i];
      label(labelled, labels[i], style);
      blit(sheet, labelled, at.x, at.y);
    }
  }
  return sheet;
}

}  // namespace skinview::image
