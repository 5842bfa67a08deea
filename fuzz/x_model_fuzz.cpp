// libFuzzer target "x_model": the DirectX .x importer (engine/model/x_loader.hpp)
// on arbitrary bytes, as text, binary or MSZIP-compressed files, with an
// empty temporary folder for textures and lowered size caps (so that small
// inputs reach the caps, and a legal claim of 2^24 vertices is no false
// out-of-memory report).
//
// Contracts beyond "no crash, no sanitizer report, no leak, bounded time and
// memory" (a violation aborts, which libFuzzer reports as a crash): every
// error starts with the file's name; a model that imports builds a runtime
// or is refused with a message (never a throw).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <string>
#include <string_view>

#include "engine/model/x_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace {

constexpr std::string_view kName = "fuzz.x";

[[noreturn]] void contractViolated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "x_model fuzz: contract violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

const std::filesystem::path& emptyFolder() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("skinview-x-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  skinview::model::XLoadOptions options;
  options.limits.maxDecompressedBytes = 4u << 20;
  options.limits.maxValues = 1u << 20;
  skinview::Result<skinview::scene::SkinnedModel> model =
      skinview::model::parseXModel(bytes, std::string(kName), emptyFolder(), options);
  if (!model) {
    if (model.error().rfind(kName, 0) != 0) contractViolated("an error message does not start with the file name", model.error());
    return 0;
  }
  skinview::Result<skinview::scene::SkinnedRuntime> runtime = skinview::scene::buildSkinnedRuntime(*model);
  (void)runtime;  // a refusal is fine; a crash is not
  return 0;
}
