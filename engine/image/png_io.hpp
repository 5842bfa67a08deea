#pragma once
// PNG files <-> Rgba8Image, with the text chunks that record how a picture was
// made (renderer, driver, software version). Used for golden images, for
// `skinview render --output` and for anything else that saves a frame.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "engine/image/image.hpp"
#include "engine/image/png_encode.hpp"
#include "engine/util/result.hpp"

namespace skinview::image {

struct PngFile {
  Rgba8Image image;
  TextChunks text;  // in file order; keys Latin-1 and values UTF-8 (see readPng)
};

// Writes `image` as an 8-bit RGBA, non-interlaced PNG with `text` as text
// chunks, in the given order (the encoder and its rules for keys and values:
// png_encode.hpp).
//
// The file is written atomically (engine/util/atomic_file.hpp): a failed
// write never leaves a half file under the final name. Missing parent folders
// are created. The file has an sRGB chunk (rendering intent perceptual): the
// pixels are display-encoded sRGB, as every picture skinview writes is.
// Output is deterministic: the same image and text give identical bytes (no
// tIME chunk, fixed compression settings) for a given libdeflate build.
//
// Errors name the path and the reason, e.g. "cannot write 'x/y.png':
// Permission denied" or "cannot create folder 'a/b' for 'a/b/c.png': Not a
// directory". The image must be non-empty with pixels.size() == w * h * 4.
Result<void> writePng(const std::filesystem::path& path, const Rgba8Image& image,
                      const TextChunks& text = {});
// The same through `encoder` (a thread's own, reused from file to file).
Result<void> writePng(const std::filesystem::path& path, const Rgba8Image& image, const TextChunks& text,
                      PngEncoder& encoder);

// Reads any PNG (palette, gray, RGB, 1..16 bits, with or without alpha or
// tRNS, interlaced or not) converted to 8-bit RGBA: gray is replicated into
// R, G and B, missing alpha becomes 255, 16-bit samples are scaled (not
// truncated) to 8 bits. No gamma or colour-profile conversion is applied: the
// stored sample values are returned as they are.
//
// Text comes from tEXt, zTXt and iTXt chunks anywhere in the file, in file
// order; tEXt/zTXt (Latin-1) are converted to UTF-8, iTXt values are UTF-8
// already.
//
// Errors name the path: a missing or unreadable file (strerror), a file that
// is not a PNG, or truncated/corrupt data (libpng's message). Corrupt input is
// reported, never a crash or a leak.
Result<PngFile> readPng(const std::filesystem::path& path);

// Value of the first chunk whose key equals `key` exactly (case-sensitive).
std::optional<std::string> findText(const TextChunks& text, std::string_view key);

}  // namespace skinview::image
