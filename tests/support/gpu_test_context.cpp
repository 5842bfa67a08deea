#include "tests/support/gpu_test_context.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace skinview::testing {
namespace {

struct SharedContext {
  std::optional<gpu::GpuContext> context;
  std::string error;
};

SharedContext& shared() {
  // Created on first use and deliberately never destroyed before exit's own
  // teardown: destroying Vulkan objects from a static destructor after the
  // test framework has finished is where validation output gets lost.
  static SharedContext* instance = [] {
    // ctest points our caches into the build tree; a test binary run by hand
    // must not write into the user's ~/.cache either.
    const std::string cache = (std::filesystem::temp_directory_path() / "skinview-test-cache").string();
    ::setenv("SKINVIEW_CACHE_DIR", cache.c_str(), 0);
    auto* s = new SharedContext;
    gpu::GpuContextOptions options;
    options.instance.validation = true;
    options.device.features.vertexPipelineStoresAndAtomics = true;  // VertexCapture
    options.instance.onValidationMessage = [](const gpu::ValidationMessage& m) {
      ADD_FAILURE() << "Vulkan validation message " << m.idName << ": " << m.text;
    };
    Result<gpu::GpuContext> created = gpu::createGpuContext(options);
    if (created) {
      s->context.emplace(std::move(created).value());
    } else {
      s->error = created.error();
    }
    return s;
  }();
  return *instance;
}

}  // namespace

gpu::GpuContext* gpuContext() {
  SharedContext& s = shared();
  if (!s.context) {
    ADD_FAILURE() << "cannot create the Vulkan context with validation: " << s.error;
    return nullptr;
  }
  return &*s.context;
}

}  // namespace skinview::testing
