#pragma once
// One Vulkan instance + device per test executable, with the validation layer
// always on. Every validation message becomes a failure of the test that was
// running when the offending call was made (the messenger calls back on the
// calling thread, inside the call).
#include "engine/gpu/device.hpp"

namespace skinview::testing {

// The shared context; fails the calling test (and returns null) when Vulkan
// cannot be set up, with the reason. Never skips.
gpu::GpuContext* gpuContext();

}  // namespace skinview::testing

// Use at the top of a GPU test: `SKINVIEW_REQUIRE_GPU(ctx);`
#define SKINVIEW_REQUIRE_GPU(name)                         \
  ::skinview::gpu::GpuContext* name = ::skinview::testing::gpuContext(); \
  ASSERT_NE(name, nullptr) << "no Vulkan context for this test"
