// libFuzzer target "gltf_model": engine/model/gltf_loader.hpp's parseGltfModel
// on arbitrary bytes (.gltf JSON text or .glb), with the default options: no
// URI may leave the base folder, which is an empty temporary directory made
// for this process, so external buffers and images never read real files.
//
// tinygltf and stb_image are Debian's shared libraries, not instrumented:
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

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  skinview::Result<skinview::scene::SkinnedModel> model = skinview::model::parseGltfModel(bytes, baseDir(), kModelName);
  if (!model && model.error().rfind(kModelName, 0) != 0)
    contractViolated("an error message does not start with the model name", model.error());
  return 0;
}
