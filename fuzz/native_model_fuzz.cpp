// libFuzzer target "native_model": engine/model/native_format.hpp's
// parseNativeModel on arbitrary text, with the default NativeLimits (what a
// user's file gets).
//
// Contracts checked beyond "no crash, no sanitizer report, no leak, bounded
// time and memory" (a violation aborts, which libFuzzer reports as a crash):
// a model that parses is written back by formatNativeModel without error, that
// text parses again, and writing it once more gives the same bytes
// (native_format.hpp: the format is exact and deterministic).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "engine/model/native_format.hpp"

namespace {

constexpr std::string_view kSourceName = "fuzz.skv.json";

[[noreturn]] void contractViolated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "native_model fuzz: contract violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  skinview::Result<skinview::scene::SkinnedModel> model = skinview::model::parseNativeModel(text, kSourceName);
  if (!model) {
    if (model.error().rfind(kSourceName, 0) != 0) contractViolated("an error message does not start with the source name", model.error());
    return 0;
  }
  skinview::Result<std::string> written = skinview::model::formatNativeModel(*model);
  if (!written) contractViolated("formatNativeModel refused a model that parseNativeModel accepted", written.error());
  skinview::Result<skinview::scene::SkinnedModel> reread = skinview::model::parseNativeModel(*written, kSourceName);
  if (!reread) contractViolated("the written model does not parse again", reread.error() + "\n" + *written);
  skinview::Result<std::string> rewritten = skinview::model::formatNativeModel(*reread);
  if (!rewritten || *rewritten != *written)
    contractViolated("writing the re-read model gives different text", *written + "\n--- became ---\n" +
                                                                          (rewritten ? *rewritten : rewritten.error()));
  return 0;
}
