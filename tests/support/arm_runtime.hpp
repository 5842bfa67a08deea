#pragma once
// Tests only: the built-in arm as a validated runtime, for the CPU tests that
// pose or draw it. A failure to build it fails the calling test.
#include <gtest/gtest.h>

#include <utility>

#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::testing {

inline scene::SkinnedRuntime armRuntime() {
  Result<scene::SkinnedRuntime> r = scene::buildSkinnedRuntime(scene::makeArmModel());
  EXPECT_TRUE(r) << r.error();
  return std::move(r).value();
}

}  // namespace skinview::testing
