// A Vulkan driver manifest's library that is no driver: it has none of the
// loader's entry points, so the loader drops it after dlopen. Loading it
// creates the file SKINVIEW_TEST_DRIVER_MARKER names, which tells a test that
// the loader opened this driver (CliEnvironment.*Driver*: which drivers
// skinview has the loader load).
#include <cstdio>
#include <cstdlib>

namespace {

[[gnu::constructor]] void markLoaded() {
  const char* marker = std::getenv("SKINVIEW_TEST_DRIVER_MARKER");
  if (marker == nullptr || *marker == '\0') return;
  if (std::FILE* f = std::fopen(marker, "w")) std::fclose(f);
}

}  // namespace
