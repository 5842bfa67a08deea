#include "engine/image/png_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "tests/image/test_support.hpp"

namespace skinview::image {
namespace {

// writePng's temporary files are ".<name>.tmp-XXXXXX" beside the target.
bool hasTemporaryFile(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp") != std::string::npos) return true;
  }
  return false;
}


using test::freshDir;
using test::noiseImage;
using test::readBytes;
using test::writeBytes;

// ---- a minimal libpng writer for formats writePng never produces ----------

// Raw description of a PNG: samples per pixel as the file stores them
// (palette index, gray, gray+alpha, RGB or RGBA), any bit depth.
struct RawPng {
  uint32_t width = 0;
  uint32_t height = 0;
  int colorType = PNG_COLOR_TYPE_GRAY;
  int bitDepth = 8;
  int interlace = PNG_INTERLACE_NONE;
  std::vector<std::vector<uint8_t>> rows;  // packed exactly as in the file
  std::vector<png_color> palette;
  std::vector<png_byte> paletteAlpha;  // tRNS for palette images
  bool hasTransparentColor = false;
  png_color_16 transparentColor{};
  // Chunks written before IDAT (compression: PNG_TEXT_COMPRESSION_NONE,
  // PNG_TEXT_COMPRESSION_zTXt, PNG_ITXT_COMPRESSION_NONE) and after it.
  std::vector<png_text> textBefore;
  std::vector<png_text> textAfter;
};

[[noreturn]] void failOnPngError(png_structp png, png_const_charp message) {
  ADD_FAILURE() << "libpng error in the test writer: " << message;
  png_longjmp(png, 1);
}

void ignorePngWarning(png_structp, png_const_charp) {}

// Only trivially destructible locals: libpng longjmps back here on error.
bool writeRawImpl(std::FILE* file, RawPng* raw, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, failOnPngError, ignorePngWarning);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, raw->width, raw->height, raw->bitDepth, raw->colorType, raw->interlace,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!raw->palette.empty()) png_set_PLTE(png, info, raw->palette.data(), static_cast<int>(raw->palette.size()));
  if (!raw->paletteAlpha.empty()) {
    png_set_tRNS(png, info, raw->paletteAlpha.data(), static_cast<int>(raw->paletteAlpha.size()), nullptr);
  }
  if (raw->hasTransparentColor) png_set_tRNS(png, info, nullptr, 0, &raw->transparentColor);
  if (!raw->textBefore.empty()) {
    png_set_text(png, info, raw->textBefore.data(), static_cast<int>(raw->textBefore.size()));
  }
  png_write_info(png, info);
  png_write_image(png, rows);
  // Text added now is written after IDAT by png_write_end.
  if (!raw->textAfter.empty()) png_set_text(png, info, raw->textAfter.data(), static_cast<int>(raw->textAfter.size()));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

void writeRaw(const std::filesystem::path& path, RawPng raw) {
  std::vector<png_bytep> rows;
  for (auto& row : raw.rows) rows.push_back(row.data());
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  const bool ok = writeRawImpl(file, &raw, rows.data());
  std::fclose(file);
  ASSERT_TRUE(ok);
}

// Packs per-pixel samples (from `samples(x, y)`, one value per channel) into
// PNG rows: MSB-first below 8 bits, big-endian at 16.
RawPng packRaw(uint32_t width, uint32_t height, int colorType, int bitDepth,
               const std::function<std::vector<uint16_t>(uint32_t, uint32_t)>& samples) {
  RawPng raw;
  raw.width = width;
  raw.height = height;
  raw.colorType = colorType;
  raw.bitDepth = bitDepth;
  for (uint32_t y = 0; y < height; ++y) {
    std::vector<uint8_t> row;
    uint32_t bitPos = 0;  // for bit depths below 8
    for (uint32_t x = 0; x < width; ++x) {
      for (const uint16_t s : samples(x, y)) {
        if (bitDepth == 16) {
          row.push_back(static_cast<uint8_t>(s >> 8));
          row.push_back(static_cast<uint8_t>(s & 0xff));
        } else if (bitDepth == 8) {
          row.push_back(static_cast<uint8_t>(s));
        } else {
          if (bitPos % 8 == 0) row.push_back(0);
          const uint32_t shift = 8 - static_cast<uint32_t>(bitDepth) - bitPos % 8;
          row.back() = static_cast<uint8_t>(row.back() | (s << shift));
          bitPos += static_cast<uint32_t>(bitDepth);
        }
      }
    }
    raw.rows.push_back(std::move(row));
  }
  return raw;
}

Rgba8Image expectedFrom(uint32_t width, uint32_t height,
                        const std::function<std::vector<uint8_t>(uint32_t, uint32_t)>& rgba) {
  Rgba8Image image(width, height);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const auto px = rgba(x, y);
      for (size_t c = 0; c < 4; ++c) image.at(x, y)[c] = px[c];
    }
  }
  return image;
}

void expectReadsAs(const std::filesystem::path& path, const Rgba8Image& expected) {
  const Result<PngFile> file = readPng(path);
  ASSERT_TRUE(file.ok()) << file.error();
  EXPECT_EQ(file->image.width, expected.width);
  EXPECT_EQ(file->image.height, expected.height);
  EXPECT_TRUE(file->image == expected) << "pixels differ after conversion to RGBA8";
}

uint8_t u8(uint32_t v) { return static_cast<uint8_t>(v & 0xff); }

// ---- round trips ---------------------------------------------------------------

TEST(PngIo, RoundTripKeepsPixelsAndText) {
  const auto dir = freshDir();
  const Rgba8Image image = noiseImage(37, 23, 7);  // odd sizes, alpha varies too
  const TextChunks text = {{"Renderer", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                           {"Driver", "Mesa 22.3.6"},
                           {"Comment", "two\nlines and \"quotes\""},
                           {"Title", "caf\xc3\xa9 \xe2\x9c\x93"},  // UTF-8, goes to iTXt
                           {"Empty", ""}};
  const auto path = dir / "round.png";
  const Result<void> written = writePng(path, image, text);
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_FALSE(hasTemporaryFile(dir)) << "the temporary file is renamed over the target";

  const Result<PngFile> read = readPng(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_TRUE(read->image == image);
  EXPECT_EQ(read->text, text);
  EXPECT_EQ(findText(read->text, "Driver"), std::optional<std::string>("Mesa 22.3.6"));
  EXPECT_EQ(findText(read->text, "driver"), std::nullopt);  // keys are case-sensitive
  EXPECT_EQ(findText(read->text, "Missing"), std::nullopt);
}

TEST(PngIo, WritingIsDeterministic) {
  const auto dir = freshDir();
  const Rgba8Image image = noiseImage(50, 40, 3);
  const TextChunks text = {{"Software", "skinview"}};
  ASSERT_TRUE(writePng(dir / "a.png", image, text).ok());
  ASSERT_TRUE(writePng(dir / "b.png", image, text).ok());
  const auto first = readBytes(dir / "a.png");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, readBytes(dir / "b.png"));
  ASSERT_TRUE(writePng(dir / "a.png", image, text).ok());  // overwriting an existing file
  EXPECT_EQ(first, readBytes(dir / "a.png"));
}

// The pixels are display-encoded sRGB: the file says so with an sRGB chunk
// (4 length bytes, "sRGB", one intent byte: 0, perceptual) before the data.
TEST(PngIo, MarksThePixelsAsSrgb) {
  const auto dir = freshDir();
  ASSERT_TRUE(writePng(dir / "a.png", noiseImage(4, 4, 1)).ok());
  const auto bytes = readBytes(dir / "a.png");
  const std::string text(bytes.begin(), bytes.end());
  const size_t chunk = text.find("sRGB");
  ASSERT_NE(chunk, std::string::npos);
  EXPECT_LT(chunk, text.find("IDAT"));
  EXPECT_EQ(text.substr(chunk - 4, 4), std::string("\0\0\0\1", 4)) << "one byte of data";
  EXPECT_EQ(bytes[chunk + 4], 0) << "rendering intent: perceptual";
}

TEST(PngIo, OnePixelImage) {
  const auto dir = freshDir();
  Rgba8Image image(1, 1);
  image.pixels = {10, 200, 30, 128};
  ASSERT_TRUE(writePng(dir / "one.png", image).ok());
  const Result<PngFile> read = readPng(dir / "one.png");
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_TRUE(read->image == image);
  EXPECT_TRUE(read->text.empty());
}

TEST(PngIo, CreatesMissingParentFolders) {
  const auto dir = freshDir();
  const auto path = dir / "a" / "b" / "c" / "deep.png";
  const Rgba8Image image = noiseImage(4, 3, 1);
  const Result<void> written = writePng(path, image);
  ASSERT_TRUE(written.ok()) << written.error();
  const Result<PngFile> read = readPng(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_TRUE(read->image == image);
}

// ---- other colour types are converted to RGBA8 ----------------------------------

TEST(PngIo, ReadsGray8AsOpaqueRgba) {
  const auto dir = freshDir();
  const auto gray = [](uint32_t x, uint32_t y) { return u8(x * 13 + y * 7); };
  writeRaw(dir / "g.png", packRaw(9, 5, PNG_COLOR_TYPE_GRAY, 8, [&](uint32_t x, uint32_t y) {
             return std::vector<uint16_t>{gray(x, y)};
           }));
  expectReadsAs(dir / "g.png", expectedFrom(9, 5, [&](uint32_t x, uint32_t y) {
                  return std::vector<uint8_t>{gray(x, y), gray(x, y), gray(x, y), 255};
                }));
}

TEST(PngIo, ReadsGray2BitExpandedTo8Bits) {
  const auto dir = freshDir();
  const auto level = [](uint32_t x, uint32_t y) { return (x + y) % 4; };
  writeRaw(dir / "g2.png", packRaw(11, 3, PNG_COLOR_TYPE_GRAY, 2, [&](uint32_t x, uint32_t y) {
             return std::vector<uint16_t>{static_cast<uint16_t>(level(x, y))};
           }));
  // Bit replication: 2-bit level v becomes v * 0x55.
  expectReadsAs(dir / "g2.png", expectedFrom(11, 3, [&](uint32_t x, uint32_t y) {
                  const uint8_t g = u8(level(x, y) * 0x55);
                  return std::vector<uint8_t>{g, g, g, 255};
                }));
}

TEST(PngIo, ReadsGrayWithTransparentColourAsAlpha) {
  const auto dir = freshDir();
  const auto gray = [](uint32_t x, uint32_t) { return u8(x * 20); };
  RawPng raw = packRaw(8, 2, PNG_COLOR_TYPE_GRAY, 8, [&](uint32_t x, uint32_t y) {
    return std::vector<uint16_t>{gray(x, y)};
  });
  raw.hasTransparentColor = true;
  raw.transparentColor.gray = 40;  // the pixels of column 2
  writeRaw(dir / "gt.png", raw);
  expectReadsAs(dir / "gt.png", expectedFrom(8, 2, [&](uint32_t x, uint32_t y) {
                  const uint8_t g = gray(x, y);
                  return std::vector<uint8_t>{g, g, g, static_cast<uint8_t>(g == 40 ? 0 : 255)};
                }));
}

TEST(PngIo, ReadsGrayAlpha16BitScaledTo8Bits) {
  const auto dir = freshDir();
  const auto g = [](uint32_t x, uint32_t y) { return u8(x * 31 + y); };
  const auto a = [](uint32_t x, uint32_t y) { return u8(255 - x * 5 - y * 3); };
  // v * 257 maps exactly onto v at 8 bits, so the expected values need no
  // knowledge of libpng's rounding.
  writeRaw(dir / "ga16.png", packRaw(7, 6, PNG_COLOR_TYPE_GRAY_ALPHA, 16, [&](uint32_t x, uint32_t y) {
             return std::vector<uint16_t>{static_cast<uint16_t>(g(x, y) * 257), static_cast<uint16_t>(a(x, y) * 257)};
           }));
  expectReadsAs(dir / "ga16.png", expectedFrom(7, 6, [&](uint32_t x, uint32_t y) {
                  return std::vector<uint8_t>{g(x, y), g(x, y), g(x, y), a(x, y)};
                }));
}

TEST(PngIo, ReadsRgb16AsOpaqueRgba8) {
  const auto dir = freshDir();
  const auto c = [](uint32_t x, uint32_t y, uint32_t ch) { return u8(x * 17 + y * 29 + ch * 60); };
  writeRaw(dir / "rgb16.png", packRaw(10, 4, PNG_COLOR_TYPE_RGB, 16, [&](uint32_t x, uint32_t y) {
             return std::vector<uint16_t>{static_cast<uint16_t>(c(x, y, 0) * 257),
                                          static_cast<uint16_t>(c(x, y, 1) * 257),
                                          static_cast<uint16_t>(c(x, y, 2) * 257)};
           }));
  expectReadsAs(dir / "rgb16.png", expectedFrom(10, 4, [&](uint32_t x, uint32_t y) {
                  return std::vector<uint8_t>{c(x, y, 0), c(x, y, 1), c(x, y, 2), 255};
                }));
}

TEST(PngIo, ReadsPaletteWithTransparencyAsRgba) {
  const auto dir = freshDir();
  const auto index = [](uint32_t x, uint32_t y) { return (x * 3 + y) % 16; };
  RawPng raw = packRaw(13, 7, PNG_COLOR_TYPE_PALETTE, 4, [&](uint32_t x, uint32_t y) {
    return std::vector<uint16_t>{static_cast<uint16_t>(index(x, y))};
  });
  for (uint32_t i = 0; i < 16; ++i) raw.palette.push_back(png_color{u8(i * 16), u8(255 - i * 10), u8(i * i)});
  raw.paletteAlpha = {0, 64, 128, 192, 250};  // entries 5..15 stay opaque
  writeRaw(dir / "pal.png", raw);
  expectReadsAs(dir / "pal.png", expectedFrom(13, 7, [&](uint32_t x, uint32_t y) {
                  const uint32_t i = index(x, y);
                  const uint8_t alpha = i < raw.paletteAlpha.size() ? raw.paletteAlpha[i] : 255;
                  return std::vector<uint8_t>{raw.palette[i].red, raw.palette[i].green, raw.palette[i].blue, alpha};
                }));
}

TEST(PngIo, ReadsInterlacedRgb) {
  const auto dir = freshDir();
  const auto c = [](uint32_t x, uint32_t y, uint32_t ch) { return u8(x * 7 + y * 11 + ch * 90); };
  RawPng raw = packRaw(19, 17, PNG_COLOR_TYPE_RGB, 8, [&](uint32_t x, uint32_t y) {
    return std::vector<uint16_t>{c(x, y, 0), c(x, y, 1), c(x, y, 2)};
  });
  raw.interlace = PNG_INTERLACE_ADAM7;
  writeRaw(dir / "adam7.png", raw);
  expectReadsAs(dir / "adam7.png", expectedFrom(19, 17, [&](uint32_t x, uint32_t y) {
                  return std::vector<uint8_t>{c(x, y, 0), c(x, y, 1), c(x, y, 2), 255};
                }));
}

TEST(PngIo, ReadsCompressedInternationalAndTrailingText) {
  const auto dir = freshDir();
  RawPng raw = packRaw(2, 2, PNG_COLOR_TYPE_GRAY, 8, [](uint32_t x, uint32_t y) {
    return std::vector<uint16_t>{static_cast<uint16_t>(x * 100 + y * 50)};
  });
  // png_text wants mutable strings.
  std::string k1 = "Plain", v1 = "caf\xe9";  // Latin-1 e-acute
  std::string k2 = "Squeezed", v2(300, 'z');
  std::string k3 = "International", v3 = "na\xc3\xafve";
  std::string k4 = "After", v4 = "written after IDAT";
  const auto chunk = [](int compression, std::string& key, std::string& value) {
    png_text t{};
    t.compression = compression;
    t.key = key.data();
    t.text = value.data();
    (compression == PNG_ITXT_COMPRESSION_NONE ? t.itxt_length : t.text_length) = value.size();
    return t;
  };
  raw.textBefore = {chunk(PNG_TEXT_COMPRESSION_NONE, k1, v1), chunk(PNG_TEXT_COMPRESSION_zTXt, k2, v2),
                    chunk(PNG_ITXT_COMPRESSION_NONE, k3, v3)};
  raw.textAfter = {chunk(PNG_TEXT_COMPRESSION_NONE, k4, v4)};
  writeRaw(dir / "text.png", raw);

  const Result<PngFile> read = readPng(dir / "text.png");
  ASSERT_TRUE(read.ok()) << read.error();
  const TextChunks expected = {{"Plain", "caf\xc3\xa9"}, {k2, v2}, {k3, v3}, {k4, v4}};
  EXPECT_EQ(read->text, expected);
}

// ---- errors ------------------------------------------------------------------------

TEST(PngIo, MissingFileIsAnErrorNamingThePath) {
  const auto path = freshDir() / "does-not-exist.png";
  const Result<PngFile> read = readPng(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find(path.string()), std::string::npos) << read.error();
  EXPECT_NE(read.error().find("No such file"), std::string::npos) << read.error();
}

TEST(PngIo, FileThatIsNotAPngIsAnError) {
  const auto dir = freshDir();
  const std::string text = "this is a text file, not a picture\n";
  writeBytes(dir / "text.png", std::vector<uint8_t>(text.begin(), text.end()));
  writeBytes(dir / "empty.png", {});
  for (const auto& path : {dir / "text.png", dir / "empty.png"}) {
    const Result<PngFile> read = readPng(path);
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().find(path.string()), std::string::npos) << read.error();
    EXPECT_NE(read.error().find("not a PNG"), std::string::npos) << read.error();
  }
}

TEST(PngIo, ReadingAFolderIsAnError) {
  const auto dir = freshDir();
  const Result<PngFile> read = readPng(dir);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find(dir.string()), std::string::npos) << read.error();
}

TEST(PngIo, TruncatedFilesAreErrorsNotCrashes) {
  const auto dir = freshDir();
  ASSERT_TRUE(writePng(dir / "full.png", noiseImage(64, 64, 11), {{"Comment", "some text"}}).ok());
  const std::vector<uint8_t> full = readBytes(dir / "full.png");
  ASSERT_GT(full.size(), 1000u);

  const auto half = dir / "half.png";
  writeBytes(half, std::vector<uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(full.size() / 2)));
  const Result<PngFile> read = readPng(half);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find(half.string()), std::string::npos) << read.error();
  EXPECT_NE(read.error().find("truncated"), std::string::npos) << read.error();

  // Every kind of cut: inside the signature, the header, the text, the image
  // data and the final IEND chunk.
  const auto cut = dir / "cut.png";
  const auto step = [&](size_t length) { return length < 64 || length > full.size() - 16 ? size_t{1} : size_t{211}; };
  for (size_t length = 0; length < full.size(); length += step(length)) {
    writeBytes(cut, std::vector<uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(length)));
    EXPECT_FALSE(readPng(cut).ok()) << "a file cut to " << length << " of " << full.size() << " bytes was accepted";
  }
}

TEST(PngIo, CorruptImageDataIsAnError) {
  const auto dir = freshDir();
  ASSERT_TRUE(writePng(dir / "good.png", noiseImage(32, 32, 5)).ok());
  std::vector<uint8_t> bytes = readBytes(dir / "good.png");
  const std::string tag = "IDAT";
  const auto it = std::search(bytes.begin(), bytes.end(), tag.begin(), tag.end());
  ASSERT_NE(it, bytes.end());
  *(it + 40) ^= 0x5a;  // inside the compressed data: the chunk CRC no longer matches
  writeBytes(dir / "bad.png", bytes);
  const Result<PngFile> read = readPng(dir / "bad.png");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find((dir / "bad.png").string()), std::string::npos) << read.error();
}

TEST(PngIo, WritingBelowARegularFileIsAnErrorNamingThePath) {
  const auto dir = freshDir();
  writeBytes(dir / "blocker", {1, 2, 3});
  const auto path = dir / "blocker" / "sub" / "x.png";
  const Result<void> written = writePng(path, noiseImage(2, 2, 1));
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().find(path.string()), std::string::npos) << written.error();
  EXPECT_NE(written.error().find("Not a directory"), std::string::npos) << written.error();
}

TEST(PngIo, WritingOverAFolderFailsAndLeavesNoTemporaryFile) {
  const auto dir = freshDir();
  std::filesystem::create_directories(dir / "taken.png");
  const Result<void> written = writePng(dir / "taken.png", noiseImage(2, 2, 1));
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().find((dir / "taken.png").string()), std::string::npos) << written.error();
  EXPECT_FALSE(hasTemporaryFile(dir)) << "a failed write leaves no temporary file";
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken.png"));
}

TEST(PngIo, RejectsMalformedImagesAndTextWithoutWriting) {
  const auto dir = freshDir();
  const auto path = dir / "never.png";
  Rgba8Image shortBuffer(4, 4);
  shortBuffer.pixels.resize(10);
  EXPECT_FALSE(writePng(path, Rgba8Image{}).ok());
  EXPECT_FALSE(writePng(path, shortBuffer).ok());
  for (const std::string& key : {std::string(), std::string(80, 'k'), std::string(" lead"), std::string("a  b"),
                                std::string("tab\tkey")}) {
    const Result<void> written = writePng(path, noiseImage(2, 2, 1), {{key, "v"}});
    ASSERT_FALSE(written.ok()) << "key '" << key << "' was accepted";
    EXPECT_NE(written.error().find(path.string()), std::string::npos) << written.error();
  }
  EXPECT_FALSE(writePng(path, noiseImage(2, 2, 1), {{"Key", std::string("nul\0byte", 8)}}).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Shards of one render may write the same file at once (a re-run over a
// running one): each writer has its own temporary file, so the file is always
// one whole picture, never a mix, and no temporary file stays behind.
TEST(PngWrite, ConcurrentWritersOfOneFileLeaveOneWholePicture) {
  const auto dir = freshDir();
  const auto path = dir / "shared.png";
  std::vector<Rgba8Image> pictures;
  for (uint32_t i = 0; i < 4; ++i) pictures.push_back(noiseImage(64, 48, 100 + i));
  std::vector<std::thread> writers;
  std::atomic<int> failures{0};
  for (uint32_t i = 0; i < pictures.size(); ++i) {
    writers.emplace_back([&, i] {
      for (int round = 0; round < 8; ++round) {
        if (!writePng(path, pictures[i]).ok()) ++failures;
      }
    });
  }
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(failures.load(), 0);
  const Result<PngFile> read = readPng(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_TRUE(std::find(pictures.begin(), pictures.end(), read.value().image) != pictures.end());
  EXPECT_FALSE(hasTemporaryFile(dir));
}

}  // namespace
}  // namespace skinview::image
