#pragma once
// Rgba8Image -> the bytes of a PNG file, in memory: the encoder behind
// writePng, and what the worker threads of a rendered sequence run.
//
// Why not libpng: libpng deflates through zlib, and zlib's deflate was half
// of the time of a rendered 1280x720 sequence. libdeflate (Debian's
// libdeflate0) compresses the same rows to about the same size in 40 % of the
// time, but only a whole buffer at once, which libpng cannot hand it. The PNG
// container around the compressed rows is a few fixed chunks (specification,
// chapter 5), so it is written here; reading stays with libpng (png_io.hpp).
//
// The file: signature, IHDR (8-bit RGBA, not interlaced), sRGB (perceptual:
// every picture skinview writes is display-encoded sRGB), the text chunks in
// order, one IDAT, IEND. Every row is filtered with Up (the difference to the
// row above): on rendered frames, mostly flat background, it gave the smallest
// files of the five filters and is the cheapest to compute. Deterministic: the
// same image and text give the same bytes for a given libdeflate version.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

struct libdeflate_compressor;

namespace skinview::image {

// One per thread: encode() reuses its buffers and its compressor's state. Not
// thread-safe; independent encoders are.
class PngEncoder {
 public:
  PngEncoder();
  ~PngEncoder();
  PngEncoder(PngEncoder&&) noexcept;
  PngEncoder& operator=(PngEncoder&&) noexcept;

  // The PNG file of `image` with `text` as tEXt chunks (pure ASCII values) or
  // uncompressed iTXt (UTF-8 otherwise), valid until the next call or the
  // encoder's end. Refuses, with the reason (no file name: the caller knows
  // it): an empty image or one whose pixels are not width * height * 4 bytes;
  // a key that is not 1..79 printable ASCII characters without leading,
  // trailing or doubled spaces (the PNG keyword rules, minus Latin-1); a value
  // with a NUL byte.
  Result<std::span<const uint8_t>> encode(const Rgba8Image& image, const TextChunks& text = {});

 private:
  struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const;
  };
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor_;
  std::vector<uint8_t> filtered_;  // the filtered rows, one filter byte each
  // libdeflate's worst case for them, not zero-filled: a frame compresses to
  // a few percent of it, and untouched pages cost no memory.
  std::unique_ptr<uint8_t[]> compressed_;
  size_t compressedCapacity_ = 0;
  std::vector<uint8_t> file_;  // the encoded file
};

}  // namespace skinview::image
