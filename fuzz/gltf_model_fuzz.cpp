// libFuzzer target "gltf_model": engine/model/gltf_loader.hpp's parseGltfModel
// on arbitrary bytes (.gltf JSON text or .glb), with the default rules: no URI
// may leave the base folder, which is an empty temporary directory made for
// this process, so external buffers and images never read real files.
//
// The size caps are lowered (fuzzLimits): at the defaults a few hundred bytes
// may legally ask for 2^24 vertices from a sparse accessor, about 2 GB under
// ASan, which would stop the run as an out-of-memory "crash" that is no bug.
// The lowered caps are reached by small inputs, so the refusal paths are
// fuzzed as well as the import.
//
// Compressed meshes are decoded too (seeds: the test character's meshopt and
// draco forms). tinygltf, stb_image, libmeshoptimizer and libdraco are
// Debian's shared libraries, not instrumented:
// libFuzzer's coverage guidance and ASan's checks of their inner accesses
// stop at their boundary (ASan still checks every allocation and our code).
//
// Contracts checked beyond "no crash, no sanitizer report, no leak, bounded
// time and memory" (a violation aborts, which libFuzzer reports as a crash):
// every error message starts with the name given (gltf_loader.hpp).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

#include "engine/model/gltf_loader.hpp"

namespace {

constexpr std::string_view kModelName = "fuzz.gltf";

std::filesystem::path& baseDir() {
  static std::filesystem::path dir;
  return dir;
}

void removeBaseDir() {
  std::error_code ec;
  std::filesystem::remove_all(baseDir(), ec);
}

[[noreturn]] void contractViolated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "gltf_model fuzz: contract violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec) /
                              ("skinview-fuzz-gltf-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_empty(dir, ec)) {
    std::fprintf(stderr, "gltf_model fuzz: cannot make an empty base folder %s\n", dir.string().c_str());
    std::exit(1);
  }
  baseDir() = dir;
  std::atexit(removeBaseDir);
  return 0;
}

namespace {

// Caps that keep the worst legal input to tens of megabytes (x 4 or so under
// ASan): 64 Ki vertices and accessor elements, 256 Ki indices and keys.
skinview::model::GltfLoadOptions fuzzOptions() {
  skinview::model::GltfLoadOptions options;
  skinview::model::GltfLimits& l = options.limits;
  l.maxAccessorElements = 1u << 16;
  l.maxAccessorComponents = 1u << 18;
  l.maxDecodedComponents = 1u << 22;
  l.maxVertices = 1u << 16;
  l.maxIndices = 1u << 18;
  l.maxAnimationKeys = 1u << 18;
  l.maxJsonValues = 1u << 20;
  l.maxTextureTexels = 1u << 20;
  l.maxImageBytes = 16u << 20;
  l.maxDataUriBytes = 1u << 20;
  l.maxResourceBytes = 4u << 20;
  l.maxDecompressedBytes = 16u << 20;  // a meshopt view may claim any length its fallback buffer's byteLength allows
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const skinview::model::GltfLoadOptions options = fuzzOptions();
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  skinview::Result<skinview::scene::SkinnedModel> model =
      skinview::model::parseGltfModel(bytes, baseDir(), kModelName, options);
  if (!model && model.error().rfind(kModelName, 0) != 0)
    contractViolated("an error message does not start with the model name", model.error());
  return 0;
}
