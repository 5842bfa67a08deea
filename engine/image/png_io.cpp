#include "engine/image/png_io.hpp"

#include "engine/image/png_encode.hpp"
#include "engine/util/atomic_file.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace skinview::image {
namespace {

// libpng reports errors by calling onPngError, which longjmps back to the
// setjmp of the calling helper below. Rules that keep this well-defined:
//  - every function that calls setjmp (decodeHeader, decodeRows)
//    has only trivially destructible locals and takes its state by pointer,
//    so a longjmp never skips a destructor or reads a clobbered local;
//  - the jump only crosses libpng's C frames and onPngError;
//  - C++ objects (vectors, strings, the FILE guard) live in the callers, which
//    never call setjmp, and own the cleanup.

constexpr int kSignatureBytes = 8;
// Refuses absurd headers (corrupt or hostile files) before allocating: 1 GiB
// of RGBA is 16k x 16k, far beyond anything Skinview renders.
constexpr uint64_t kMaxDecodedBytes = uint64_t{1} << 30;

// Filled by the libpng callbacks. Trivially destructible: it lives in frames
// that longjmp crosses.
struct PngErrorSink {
  char message[256];
  int savedErrno;  // errno when the error was raised, for I/O failures
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  sink->savedErrno = errno;
  std::snprintf(sink->message, sizeof sink->message, "%s",
                message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

// Warnings (bad ancillary CRCs, odd sRGB profiles) do not stop decoding and
// must not clutter test output, so they are dropped.
void onPngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

std::string errnoText(int error) { return std::error_code(error, std::generic_category()).message(); }

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

// ---- reading ---------------------------------------------------------------

// Everything the decode helpers touch. Trivially destructible; the libpng
// structs are released by ReadStructs in readPng.
struct DecodeState {
  std::FILE* file;
  png_structp png;
  png_infop info;
  uint32_t width;
  uint32_t height;
  PngErrorSink sink;
};

// Reads the header and sets up the conversion of every PNG flavour to RGBA8.
bool decodeHeader(DecodeState* s) {
  if (setjmp(png_jmpbuf(s->png))) return false;
  png_structp png = s->png;
  png_infop info = s->info;
  png_init_io(png, s->file);
  png_set_sig_bytes(png, kSignatureBytes);
  png_read_info(png, info);

  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  // tRNS becomes a real alpha channel; the filler below then finds RGBA rows
  // and leaves them alone.
  if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  // Scaling rounds (v * 255 / 65535); stripping would truncate.
  if (bitDepth == 16) png_set_scale_16(png);
  if ((colorType & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  if ((colorType & PNG_COLOR_MASK_ALPHA) == 0) png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  s->width = png_get_image_width(png, info);
  s->height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != size_t{s->width} * 4) {
    png_error(png, "unexpected row layout after conversion to RGBA8");
  }
  return true;
}

// Decodes the pixels into `rows` (one pointer per row, width * 4 bytes each)
// and reads the chunks after the image data, which may hold more text.
bool decodeRows(DecodeState* s, png_bytepp rows) {
  if (setjmp(png_jmpbuf(s->png))) return false;
  png_read_image(s->png, rows);
  png_read_end(s->png, s->info);
  return true;
}

// Owns the libpng read structs of a DecodeState.
class ReadStructs {
 public:
  explicit ReadStructs(DecodeState* state) : state_(state) {}
  ReadStructs(const ReadStructs&) = delete;
  ReadStructs& operator=(const ReadStructs&) = delete;
  ~ReadStructs() {
    png_infop* info = state_->info != nullptr ? &state_->info : nullptr;
    if (state_->png != nullptr) png_destroy_read_struct(&state_->png, info, nullptr);
  }

 private:
  DecodeState* state_;
};

std::string latin1ToUtf8(const char* text) {
  std::string out;
  for (const char c : std::string_view(text)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out.push_back(c);
    } else {
      out.push_back(static_cast<char>(0xc0 | (byte >> 6)));
      out.push_back(static_cast<char>(0x80 | (byte & 0x3f)));
    }
  }
  return out;
}

TextChunks collectText(png_structp png, png_infop info) {
  png_textp chunks = nullptr;
  int count = 0;
  png_get_text(png, info, &chunks, &count);
  TextChunks text;
  text.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const png_text& chunk = chunks[i];
    const bool utf8 = chunk.compression == PNG_ITXT_COMPRESSION_NONE ||
                      chunk.compression == PNG_ITXT_COMPRESSION_zTXt;
    const char* value = chunk.text != nullptr ? chunk.text : "";
    text.emplace_back(latin1ToUtf8(chunk.key), utf8 ? std::string(value) : latin1ToUtf8(value));
  }
  return text;
}

}  // namespace

Result<void> writePng(const std::filesystem::path& path, const Rgba8Image& image, const TextChunks& text) {
  PngEncoder encoder;
  return writePng(path, image, text, encoder);
}

Result<void> writePng(const std::filesystem::path& path, const Rgba8Image& image, const TextChunks& text,
                      PngEncoder& encoder) {
  const std::string shown = path.string();
  Result<std::span<const uint8_t>> bytes = encoder.encode(image, text);
  if (!bytes) return makeError(fmt::format("cannot write '{}': {}", shown, bytes.error()), bytes.failure().kind);
  // Written atomically (engine/util/atomic_file.hpp): concurrent writers
  // (shards of one render) never share a half-written file, and readers see
  // the old picture or the new one.
  return writeFileAtomically(
      path,
      [&](std::FILE* file) -> Result<void> {
        if (std::fwrite(bytes->data(), 1, bytes->size(), file) != bytes->size()) return makeError(errnoText(errno));
        return {};
      },
      shown);
}

Result<PngFile> readPng(const std::filesystem::path& path) {
  const std::string shown = path.string();
  FileHandle file(std::fopen(path.c_str(), "rb"));
  if (!file) return makeError(fmt::format("cannot read '{}': {}", shown, errnoText(errno)));

  png_byte signature[kSignatureBytes] = {};
  const size_t got = std::fread(signature, 1, sizeof signature, file.get());
  if (got < sizeof signature && std::ferror(file.get()) != 0) {
    return makeError(fmt::format("cannot read '{}': {}", shown, errnoText(errno)));
  }
  if (got < sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0) {
    return makeError(fmt::format("cannot read '{}': not a PNG file", shown));
  }

  DecodeState state{};
  state.file = file.get();
  state.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state.sink, onPngError, onPngWarning);
  if (state.png == nullptr) return makeError(fmt::format("cannot read '{}': libpng could not allocate", shown));
  const ReadStructs owner(&state);
  state.info = png_create_info_struct(state.png);
  if (state.info == nullptr) return makeError(fmt::format("cannot read '{}': libpng could not allocate", shown));

  const auto corrupt = [&] {
    if (std::ferror(state.file) != 0 && state.sink.savedErrno != 0) {
      return makeError(fmt::format("cannot read '{}': {}", shown, errnoText(state.sink.savedErrno)));
    }
    return makeError(fmt::format("cannot read '{}': corrupt or truncated PNG data ({})", shown, state.sink.message));
  };

  if (!decodeHeader(&state)) return corrupt();
  const uint64_t bytes = uint64_t{state.width} * state.height * 4;
  if (bytes > kMaxDecodedBytes) {
    return makeError(fmt::format("cannot read '{}': {}x{} is too large (limit {} MiB of RGBA)", shown, state.width,
                                 state.height, kMaxDecodedBytes >> 20));
  }

  PngFile out;
  out.image = Rgba8Image(state.width, state.height);
  std::vector<png_bytep> rows(state.height);
  for (uint32_t y = 0; y < state.height; ++y) rows[y] = out.image.at(0, y);
  if (!decodeRows(&state, rows.data())) return corrupt();
  out.text = collectText(state.png, state.info);
  return out;
}

std::optional<std::string> findText(const TextChunks& text, std::string_view key) {
  for (const auto& [k, v] : text) {
    if (k == key) return v;
  }
  return std::nullopt;
}

}  // namespace skinview::image
