#include "engine/image/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/image/text_label.hpp"
#include "tests/support/golden.hpp"

namespace skinview::image {
namespace {

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "'" << (haystack) << "' lacks '" << (needle) << "'"

Rgba8Image flat(uint32_t w, uint32_t h, Rgba8 c) {
  Rgba8Image image(w, h);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) std::copy(c.begin(), c.end(), image.at(x, y));
  }
  return image;
}

Rgba8 pixel(const Rgba8Image& image, uint32_t x, uint32_t y) {
  const uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2], p[3]};
}

const std::vector<Rgba8> kColours = {{200, 30, 30, 255},  {30, 200, 30, 255},  {30, 30, 200, 255},
                                     {230, 230, 40, 255}, {250, 250, 250, 255}, {40, 200, 200, 128}};

std::vector<Rgba8Image> flatCells(uint32_t w, uint32_t h, size_t count) {
  std::vector<Rgba8Image> cells;
  for (size_t i = 0; i < count; ++i) cells.push_back(flat(w, h, kColours[i]));
  return cells;
}

bool inside(uint32_t x, uint32_t y, int64_t bx, int64_t by, int64_t bw, int64_t bh) {
  return x >= bx && y >= by && x < bx + bw && y < by + bh;
}

TEST(ContactSheet, CellsLandRowByRowWithGapsAndEmptyCells) {
  ContactSheetStyle style;
  style.gap = 3;
  style.gapColor = {1, 2, 3, 255};
  style.emptyColor = {9, 8, 7, 255};
  const std::vector<Rgba8Image> cells = flatCells(10, 8, 5);
  Result<Rgba8Image> sheet = composeContactSheet(cells, 3, 2, {}, style);
  ASSERT_TRUE(sheet.ok()) << sheet.error();
  ASSERT_EQ(sheet->width, 3u * 10 + 4 * 3);
  ASSERT_EQ(sheet->height, 2u * 8 + 3 * 3);
  for (uint32_t y = 0; y < sheet->height; ++y) {
    for (uint32_t x = 0; x < sheet->width; ++x) {
      Rgba8 want = style.gapColor;
      for (uint32_t i = 0; i < 6; ++i) {
        // Row by row: cell i is in column i % 3 and row i / 3.
        const int64_t ox = 3 + (i % 3) * (10 + 3), oy = 3 + (i / 3) * (8 + 3);
        if (inside(x, y, ox, oy, 10, 8)) want = i < 5 ? kColours[i] : style.emptyColor;
      }
      ASSERT_EQ(pixel(*sheet, x, y), want) << x << "," << y;
    }
  }
  // The origins the label test relies on are the same.
  for (uint32_t i = 0; i < 6; ++i) {
    EXPECT_EQ(contactSheetCellOrigin(i, 3, 10, 8, 3).x, 3 + (i % 3) * 13u) << i;
    EXPECT_EQ(contactSheetCellOrigin(i, 3, 10, 8, 3).y, 3 + (i / 3) * 11u) << i;
  }
}

TEST(ContactSheet, LabelsChangePixelsInsideTheirBoxOnly) {
  const std::vector<Rgba8Image> cells = flatCells(160, 120, 6);
  const std::vector<std::string> labels = {"t=0.00 s", "t=0.40 s", "t=0.80 s", "t=1.20 s", "", "t=2.00 s"};
  ContactSheetStyle style;
  Result<Rgba8Image> plain = composeContactSheet(cells, 3, 2, {}, style);
  Result<Rgba8Image> labelled = composeContactSheet(cells, 3, 2, labels, style);
  ASSERT_TRUE(plain.ok() && labelled.ok());
  TextStyle ts;
  ts.scale = labelScaleFor(160, 120);
  ASSERT_EQ(ts.scale, 2u);
  ts.backing = style.labelBacking;
  std::vector<size_t> changedPerCell(6, 0);
  for (uint32_t y = 0; y < plain->height; ++y) {
    for (uint32_t x = 0; x < plain->width; ++x) {
      if (pixel(*plain, x, y) == pixel(*labelled, x, y)) continue;
      bool inBox = false;
      for (uint32_t i = 0; i < 6; ++i) {
        const CellOrigin o = contactSheetCellOrigin(i, 3, 160, 120, style.gap);
        const TextBox box = measureText(labels[i], ts);
        // Bottom-left, one scale unit in from the edges.
        if (!labels[i].empty() && inside(x, y, o.x + ts.scale, o.y + 120 - ts.scale - box.height, box.width, box.height)) {
          inBox = true;
          ++changedPerCell[i];
        }
      }
      ASSERT_TRUE(inBox) << "pixel " << x << "," << y << " changed outside every label box";
    }
  }
  for (uint32_t i = 0; i < 6; ++i) {
    if (labels[i].empty()) {
      EXPECT_EQ(changedPerCell[i], 0u);
    } else {
      // The whole box changes: the translucent backing darkens every pixel of it.
      const TextBox box = measureText(labels[i], ts);
      EXPECT_EQ(changedPerCell[i], size_t{box.width} * box.height) << i;
    }
  }
  // Legible at 160x120: the label is at least 18 pixels tall (9 font units at scale 2).
  TextStyle two;
  two.scale = 2;
  EXPECT_GE(measureText("t=1.20 s", two).height, 18u);
}

TEST(ContactSheet, LabelScaleFollowsTheCellSizeAndShrinksToFit) {
  EXPECT_EQ(labelScaleFor(96, 72), 1u);
  EXPECT_EQ(labelScaleFor(160, 120), 2u);
  EXPECT_EQ(labelScaleFor(320, 240), 4u);
  EXPECT_EQ(labelScaleFor(4000, 3000), 4u);
  EXPECT_EQ(labelScaleFor(10, 10), 1u);
  // A long label in a narrow cell is drawn smaller rather than cut.
  ContactSheetStyle style;
  style.labelScale = 4;
  const std::vector<Rgba8Image> cells = flatCells(100, 100, 1);
  const std::vector<std::string> labels = {"t=10.00 s"};
  Result<Rgba8Image> sheet = composeContactSheet(cells, 1, 1, labels, style);
  ASSERT_TRUE(sheet.ok());
  // The rightmost column of the cell is untouched: the label fits.
  for (uint32_t y = 0; y < 100; ++y) EXPECT_EQ(pixel(*sheet, style.gap + 99, style.gap + y), kColours[0]);
}

TEST(ContactSheet, ErrorsNameTheCellAndTheSize) {
  std::vector<Rgba8Image> cells = flatCells(10, 8, 3);
  cells[2] = flat(10, 9, kColours[2]);
  Result<Rgba8Image> r = composeContactSheet(cells, 2, 2, {});
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "cell 2 is 10x9 but cell 0 is 10x8");
  cells[2] = flat(10, 8, kColours[2]);
  cells[1].pixels.pop_back();
  r = composeContactSheet(cells, 2, 2, {});
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "cell 1 (10x8)");
  cells[1] = flat(10, 8, kColours[1]);
  r = composeContactSheet(cells, 1, 2, {});
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "room for 2 cells, not 3");
  const std::vector<std::string> twoLabels = {"a", "b"};
  r = composeContactSheet(cells, 2, 2, twoLabels);
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "2 labels for 3 cells");
  EXPECT_FALSE(composeContactSheet({}, 2, 2, {}).ok());
  EXPECT_FALSE(composeContactSheet(cells, 0, 2, {}).ok());

  // Too wide: 64 columns of 300 pixels and 65 gaps of 2.
  const std::vector<Rgba8Image> wide = {Rgba8Image(300, 10)};
  r = composeContactSheet(wide, 64, 1, {});
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "would be 19330x14 pixels: at most 16384 per side");
  // Within the sides but too many pixels: 8x5 cells of 2000x2000.
  const std::vector<Rgba8Image> big = {Rgba8Image(2000, 2000)};
  r = composeContactSheet(big, 8, 5, {});
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "would be 16018x10012 pixels");
  EXPECT_CONTAINS(r.error(), "128 Mpixels");
}

TEST(TextLabel, MeasuresTheInkAndThePadding) {
  TextStyle ts;
  ts.scale = 3;
  const TextBox ink = measureText("t=1.20 s", ts);
  EXPECT_EQ(ink.height, 9u * 3);
  EXPECT_GT(ink.width, 0u);
  EXPECT_EQ(ink.width % 3, 0u);
  ts.backing = Rgba8{0, 0, 0, 128};
  ts.padding = 2;
  const TextBox padded = measureText("t=1.20 s", ts);
  EXPECT_EQ(padded.width, ink.width + 2 * 2 * 3);
  EXPECT_EQ(padded.height, ink.height + 2 * 2 * 3);
  EXPECT_EQ(measureText("a\nb", TextStyle{}).height, 12u + 9u);
  EXPECT_EQ(measureText("", TextStyle{}), TextBox{});
  EXPECT_EQ(measureText("   ", TextStyle{}), TextBox{});
}

TEST(TextLabel, InkAndBackingBlendOnceInsideTheBox) {
  Rgba8Image image = flat(80, 30, {255, 255, 255, 255});
  TextStyle ts;
  ts.scale = 2;
  ts.color = {255, 0, 0, 128};
  ts.backing = Rgba8{0, 0, 0, 128};
  const TextBox box = drawText(image, 5, 4, "HX#8", ts);
  EXPECT_EQ(box.x, 5);
  EXPECT_EQ(box.y, 4);
  const Rgba8 backed = {127, 127, 127, 255};   // black at 128/255 over white
  const Rgba8 inked = {191, 63, 63, 255};      // then red at 128/255 over that
  size_t inkPixels = 0;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const Rgba8 p = pixel(image, x, y);
      if (!inside(x, y, box.x, box.y, box.width, box.height)) {
        ASSERT_EQ(p, (Rgba8{255, 255, 255, 255})) << x << "," << y;
      } else if (p != backed) {
        ASSERT_EQ(p, inked) << x << "," << y << ": strokes that meet must not blend twice";
        ++inkPixels;
      }
    }
  }
  EXPECT_GT(inkPixels, 40u);
  EXPECT_EQ(inkPixels % 4, 0u);  // scale 2: whole 2x2 blocks
}

TEST(TextLabel, ClipsAtTheImageEdgesLikeACrop) {
  // Drawing partly outside equals drawing inside a larger image and cropping.
  TextStyle ts;
  ts.scale = 2;
  ts.backing = Rgba8{20, 40, 60, 200};
  for (const auto& [x, y] : std::vector<std::pair<int32_t, int32_t>>{{-7, -5}, {30, 12}, {-200, 3}, {5, 100}, {-3, 20}}) {
    Rgba8Image small = flat(40, 24, {90, 90, 90, 255});
    drawText(small, x, y, "Wq0|%", ts);
    const int32_t margin = 300;
    Rgba8Image big = flat(40 + 2 * margin, 24 + 2 * margin, {90, 90, 90, 255});
    drawText(big, x + margin, y + margin, "Wq0|%", ts);
    for (uint32_t py = 0; py < small.height; ++py) {
      for (uint32_t px = 0; px < small.width; ++px) {
        ASSERT_EQ(pixel(small, px, py), pixel(big, px + margin, py + margin)) << x << "," << y << " at " << px << "," << py;
      }
    }
  }
}

TEST(TextLabel, NonAsciiIsDrawnAsAQuestionMarkAndOutputIsDeterministic) {
  Rgba8Image a = flat(30, 16, {0, 0, 0, 255}), b = a, c = a;
  drawText(a, 1, 1, "\x80\t", TextStyle{});
  drawText(b, 1, 1, "??", TextStyle{});
  drawText(c, 1, 1, "??", TextStyle{});
  EXPECT_EQ(a, b);
  EXPECT_EQ(b, c);
  EXPECT_NE(b, flat(30, 16, {0, 0, 0, 255}));
}

// A 3x2 sheet of flat 160x120 cells with time labels, one of them light (the
// backing keeps white text legible) and one translucent.
TEST(ContactSheetGolden, FlatCellsWithLabels) {
  const std::vector<Rgba8Image> cells = flatCells(160, 120, 6);
  std::vector<std::string> labels;
  for (float t : {0.0f, 0.4f, 0.8f, 1.2f, 1.6f, 2.0f}) labels.push_back(contactSheetTimeLabel(t));
  EXPECT_EQ(labels[3], "t=1.20 s");
  Result<Rgba8Image> sheet = composeContactSheet(cells, 3, 2, labels);
  ASSERT_TRUE(sheet.ok()) << sheet.error();
  GoldenOptions golden;
  golden.baselinePath = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "tests/golden/contact_sheet_flat.png";
  golden.outputDir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "golden";
  golden.name = "contact_sheet_flat";
  // Drawn on the CPU: exact on every machine.
  golden.thresholds.channelTolerance = 0;
  golden.thresholds.neighbourhoodRadius = 0;
  golden.thresholds.maxDifferingFraction = 0.0;
  const GoldenOutcome outcome = checkGolden(*sheet, {{"Software", "skinview contact sheet (CPU)"}}, golden);
  EXPECT_TRUE(outcome.pass) << outcome.message;
}

}  // namespace
}  // namespace skinview::image
