#include "engine/image/png_encode.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include <fmt/format.h>

namespace skinview::image {
namespace {

// libdeflate's level 6: files about as small as zlib's default level, which
// the golden images and earlier outputs were written with.
constexpr int kCompressionLevel = 6;
constexpr size_t kMaxKeyLength = 79;  // PNG specification, section 11.3.4
constexpr uint8_t kFilterUp = 2;
// IDAT chunks of at most this many bytes (a chunk's length is below 2^31).
constexpr size_t kMaxChunkData = size_t{1} << 30;
constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Why a key is not a valid PNG keyword, or nothing when it is. Stricter than
// the specification (ASCII only) so that a reader never sees a key that
// Latin-1 and UTF-8 spell differently.
std::optional<std::string> keyProblem(const std::string& key) {
  if (key.empty()) return "is empty";
  if (key.size() > kMaxKeyLength) return fmt::format("is longer than {} characters", kMaxKeyLength);
  for (const char c : key) {
    if (c < 0x20 || c > 0x7e) return std::string("contains a character that is not printable ASCII");
  }
  if (key.front() == ' ' || key.back() == ' ') return std::string("starts or ends with a space");
  if (key.find("  ") != std::string::npos) return std::string("contains two spaces in a row");
  return std::nullopt;
}

bool isAscii(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  const uint8_t bytes[4] = {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                            static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
  out.insert(out.end(), bytes, bytes + 4);
}

// Appends the chunk whose data are the `length` bytes already at the end of
// `out` after its 8-byte header slot at `start`: fills in length and type,
// appends the CRC of type and data.
void closeChunk(std::vector<uint8_t>& out, size_t start, const char (&type)[5]) {
  const size_t length = out.size() - start - 8;
  uint8_t* header = out.data() + start;
  for (int i = 0; i < 4; ++i) header[i] = static_cast<uint8_t>(length >> (24 - 8 * i));
  std::memcpy(header + 4, type, 4);
  putU32(out, libdeflate_crc32(0, out.data() + start + 4, length + 4));
}

size_t openChunk(std::vector<uint8_t>& out) {
  const size_t start = out.size();
  out.resize(start + 8);
  return start;
}

void appendBytes(std::vector<uint8_t>& out, const std::string& s) { out.insert(out.end(), s.begin(), s.end()); }

// Row y of the picture, Up-filtered, behind its filter byte.
void filterUp(const uint8_t* __restrict row, const uint8_t* __restrict above, uint8_t* __restrict out, size_t bytes) {
  out[0] = kFilterUp;
  ++out;
  if (above == nullptr) {
    std::memcpy(out, row, bytes);
    return;
  }
  for (size_t i = 0; i < bytes; ++i) out[i] = static_cast<uint8_t>(row[i] - above[i]);
}

}  // namespace

void PngEncoder::CompressorDeleter::operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }

PngEncoder::PngEncoder() : compressor_(libdeflate_alloc_compressor(kCompressionLevel)) {}
PngEncoder::~PngEncoder() = default;
PngEncoder::PngEncoder(PngEncoder&&) noexcept = default;
PngEncoder& PngEncoder::operator=(PngEncoder&&) noexcept = default;

Result<std::span<const uint8_t>> PngEncoder::encode(const Rgba8Image& image, const TextChunks& text) {
  if (image.width == 0 || image.height == 0) {
    return makeError(fmt::format("the image is empty ({}x{})", image.width, image.height), ErrorKind::InvalidArgument);
  }
  if (image.width > 0x7fffffffu || image.height > 0x7fffffffu) {
    return makeError(fmt::format("{}x{} is beyond PNG's 2^31 - 1 pixels a side", image.width, image.height),
                     ErrorKind::InvalidArgument);
  }
  if (image.pixels.size() != image.pixelCount() * 4) {
    return makeError(fmt::format("a {}x{} image needs {} bytes of pixels, it holds {}", image.width, image.height,
                                 image.pixelCount() * 4, image.pixels.size()),
                     ErrorKind::InvalidArgument);
  }
  for (const auto& [key, value] : text) {
    if (auto problem = keyProblem(key)) {
      return makeError(fmt::format("text key '{}' {}", key, *problem), ErrorKind::InvalidArgument);
    }
    if (value.find('\0') != std::string::npos) {
      return makeError(fmt::format("the value of text key '{}' contains a NUL byte", key), ErrorKind::InvalidArgument);
    }
  }
  if (!compressor_) return makeError("libdeflate could not allocate its compressor", ErrorKind::Failed);

  const size_t stride = size_t{image.width} * 4;
  filtered_.resize((stride + 1) * image.height);
  for (uint32_t y = 0; y < image.height; ++y) {
    const uint8_t* row = image.pixels.data() + y * stride;
    filterUp(row, y == 0 ? nullptr : row - stride, filtered_.data() + y * (stride + 1), stride);
  }

  file_.clear();
  file_.insert(file_.end(), std::begin(kSignature), std::end(kSignature));
  size_t chunk = openChunk(file_);
  putU32(file_, image.width);
  putU32(file_, image.height);
  const uint8_t header[5] = {8, 6, 0, 0, 0};  // 8 bits, RGBA, deflate, adaptive filtering, not interlaced
  file_.insert(file_.end(), header, header + 5);
  closeChunk(file_, chunk, "IHDR");
  chunk = openChunk(file_);
  file_.push_back(0);  // rendering intent: perceptual
  closeChunk(file_, chunk, "sRGB");
  for (const auto& [key, value] : text) {
    chunk = openChunk(file_);
    appendBytes(file_, key);
    file_.push_back(0);
    if (isAscii(value)) {
      appendBytes(file_, value);
      closeChunk(file_, chunk, "tEXt");
    } else {
      const uint8_t uncompressedNoLanguage[4] = {0, 0, 0, 0};  // flag, method, language "", translated key ""
      file_.insert(file_.end(), uncompressedNoLanguage, uncompressedNoLanguage + 4);
      appendBytes(file_, value);
      closeChunk(file_, chunk, "iTXt");
    }
  }

  // The zlib stream, in IDAT chunks of at most kMaxChunkData bytes (one for
  // any real picture).
  const size_t bound = libdeflate_zlib_compress_bound(compressor_.get(), filtered_.size());
  if (bound > compressedCapacity_) {
    compressed_.reset(new uint8_t[bound]);  // uninitialised on purpose
    compressedCapacity_ = bound;
  }
  const size_t compressed =
      libdeflate_zlib_compress(compressor_.get(), filtered_.data(), filtered_.size(), compressed_.get(), bound);
  if (compressed == 0) return makeError("libdeflate could not compress the rows", ErrorKind::Failed);
  for (size_t at = 0; at < compressed; at += kMaxChunkData) {
    const size_t part = std::min(kMaxChunkData, compressed - at);
    chunk = openChunk(file_);
    file_.insert(file_.end(), compressed_.get() + at, compressed_.get() + at + part);
    closeChunk(file_, chunk, "IDAT");
  }
  chunk = openChunk(file_);
  closeChunk(file_, chunk, "IEND");
  return std::span<const uint8_t>(file_);
}

}  // namespace skinview::image
