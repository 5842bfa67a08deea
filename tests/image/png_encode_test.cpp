// The PNG encoder checked against independent code: zlib's crc32 and inflate
// read back what libdeflate wrote, chunk by chunk, and the rows are unfiltered
// here. png_io_test reads the same files with libpng.
#include "engine/image/png_encode.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <string>
#include <vector>

#include "tests/image/test_support.hpp"

namespace skinview::image {
namespace {

struct Chunk {
  std::string type;
  std::vector<uint8_t> data;
  bool crcMatches = false;
};

uint32_t readU32(const uint8_t* p) {
  return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | uint32_t{p[3]};
}

// The chunks of a PNG file; fails the test when the structure is broken.
std::vector<Chunk> chunksOf(std::span<const uint8_t> file) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<Chunk> chunks;
  EXPECT_GE(file.size(), 8u);
  EXPECT_EQ(std::memcmp(file.data(), signature, 8), 0);
  size_t at = 8;
  while (at + 12 <= file.size()) {
    const uint32_t length = readU32(file.data() + at);
    EXPECT_LE(at + 12 + length, file.size());
    if (at + 12 + length > file.size()) break;
    Chunk c;
    c.type.assign(reinterpret_cast<const char*>(file.data() + at + 4), 4);
    c.data.assign(file.data() + at + 8, file.data() + at + 8 + length);
    const uLong crc = crc32(0L, file.data() + at + 4, length + 4);
    c.crcMatches = crc == readU32(file.data() + at + 8 + length);
    chunks.push_back(std::move(c));
    at += 12 + length;
  }
  EXPECT_EQ(at, file.size()) << "bytes after the last chunk";
  return chunks;
}

// Inflates the IDAT stream with zlib and undoes the filters (all five kinds,
// so that the test does not assume the encoder's choice).
Rgba8Image decodeRows(const std::vector<Chunk>& chunks, uint32_t width, uint32_t height) {
  std::vector<uint8_t> stream;
  for (const Chunk& c : chunks) {
    if (c.type == "IDAT") stream.insert(stream.end(), c.data.begin(), c.data.end());
  }
  const size_t stride = size_t{width} * 4;
  std::vector<uint8_t> raw((stride + 1) * height);
  uLongf size = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &size, stream.data(), stream.size()), Z_OK);
  EXPECT_EQ(size, raw.size());
  Rgba8Image image(width, height);
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t filter = raw[y * (stride + 1)];
    const uint8_t* in = &raw[y * (stride + 1) + 1];
    uint8_t* out = &image.pixels[y * stride];
    const uint8_t* up = y > 0 ? out - stride : nullptr;
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= 4 ? out[x - 4] : 0;
      const int b = up ? up[x] : 0;
      const int c = up && x >= 4 ? up[x - 4] : 0;
      int predictor = 0;
      switch (filter) {
        case 0: predictor = 0; break;
        case 1: predictor = a; break;
        case 2: predictor = b; break;
        case 3: predictor = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c;
          const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: ADD_FAILURE() << "filter type " << int{filter} << " in row " << y; return image;
      }
      out[x] = static_cast<uint8_t>(in[x] + predictor);
    }
  }
  return image;
}

TEST(PngEncode, ChunksAreWellFormedInOrderAndCrcChecked) {
  const Rgba8Image image = test::noiseImage(37, 23, 5);
  PngEncoder encoder;
  Result<std::span<const uint8_t>> file = encoder.encode(image, {{"Software", "skinview"}, {"Title", "Bräu"}});
  ASSERT_TRUE(file) << file.error();
  const std::vector<Chunk> chunks = chunksOf(*file);
  std::vector<std::string> types;
  for (const Chunk& c : chunks) {
    types.push_back(c.type);
    EXPECT_TRUE(c.crcMatches) << c.type;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "sRGB", "tEXt", "iTXt", "IDAT", "IEND"}));
  ASSERT_EQ(chunks[0].data.size(), 13u);
  EXPECT_EQ(readU32(chunks[0].data.data()), 37u);
  EXPECT_EQ(readU32(chunks[0].data.data() + 4), 23u);
  EXPECT_EQ(std::vector<uint8_t>(chunks[0].data.begin() + 8, chunks[0].data.end()),
            (std::vector<uint8_t>{8, 6, 0, 0, 0}));
  EXPECT_EQ(chunks[1].data, std::vector<uint8_t>{0});
  EXPECT_EQ(std::string(chunks[2].data.begin(), chunks[2].data.end()), std::string("Software\0skinview", 17));
  // iTXt: key, NUL, uncompressed, method 0, empty language and translated key.
  EXPECT_EQ(std::string(chunks[3].data.begin(), chunks[3].data.end()), std::string("Title\0\0\0\0\0Bräu", 15));
  EXPECT_TRUE(chunks[5].data.empty());
}

TEST(PngEncode, TheRowsInflateAndUnfilterToThePixels) {
  for (const auto& [w, h] : {std::pair{1u, 1u}, {3u, 200u}, {640u, 480u}}) {
    const Rgba8Image image = test::noiseImage(w, h, w + h);
    PngEncoder encoder;
    Result<std::span<const uint8_t>> file = encoder.encode(image);
    ASSERT_TRUE(file) << file.error();
    EXPECT_EQ(decodeRows(chunksOf(*file), w, h).pixels, image.pixels) << w << "x" << h;
  }
}

TEST(PngEncode, FlatPicturesCompressWell) {
  Rgba8Image image(1280, 720);
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = 40, image.pixels[i + 1] = 44, image.pixels[i + 2] = 52, image.pixels[i + 3] = 255;
  }
  PngEncoder encoder;
  Result<std::span<const uint8_t>> file = encoder.encode(image);
  ASSERT_TRUE(file) << file.error();
  EXPECT_LT(file->size(), 16u * 1024u) << "3.7 MB of one colour";
  EXPECT_EQ(decodeRows(chunksOf(*file), 1280, 720).pixels, image.pixels);
}

TEST(PngEncode, AReusedEncoderGivesTheBytesOfAFreshOne) {
  PngEncoder reused;
  for (const Rgba8Image& image : {test::noiseImage(300, 200, 1), test::noiseImage(20, 10, 2),
                                  test::noiseImage(301, 199, 3)}) {
    Result<std::span<const uint8_t>> a = reused.encode(image, {{"k", "v"}});
    ASSERT_TRUE(a) << a.error();
    const std::vector<uint8_t> first(a->begin(), a->end());
    PngEncoder fresh;
    Result<std::span<const uint8_t>> b = fresh.encode(image, {{"k", "v"}});
    ASSERT_TRUE(b) << b.error();
    EXPECT_EQ(first, std::vector<uint8_t>(b->begin(), b->end()));
  }
}

TEST(PngEncode, RefusesWhatAPngCannotHoldWithTheReason) {
  PngEncoder encoder;
  const Rgba8Image image = test::noiseImage(4, 4, 1);
  const auto refused = [&](const Rgba8Image& picture, const TextChunks& text, const std::string& reason) {
    Result<std::span<const uint8_t>> r = encoder.encode(picture, text);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), reason);
    EXPECT_EQ(r.failure().kind, ErrorKind::InvalidArgument);
  };
  refused(Rgba8Image{}, {}, "the image is empty (0x0)");
  Rgba8Image shortPixels = image;
  shortPixels.pixels.pop_back();
  refused(shortPixels, {}, "a 4x4 image needs 64 bytes of pixels, it holds 63");
  refused(image, {{"", "v"}}, "text key '' is empty");
  refused(image, {{" a", "v"}}, "text key ' a' starts or ends with a space");
  refused(image, {{"a  b", "v"}}, "text key 'a  b' contains two spaces in a row");
  refused(image, {{"Bräu", "v"}}, "text key 'Bräu' contains a character that is not printable ASCII");
  refused(image, {{std::string(80, 'k'), "v"}}, "text key '" + std::string(80, 'k') + "' is longer than 79 characters");
  refused(image, {{"k", std::string("a\0b", 3)}}, "the value of text key 'k' contains a NUL byte");
}

}  // namespace
}  // namespace skinview::image
