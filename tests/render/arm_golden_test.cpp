#include <gtest/gtest.h>

#include <filesystem>

#include "engine/render/offscreen_render.hpp"
#include "tests/support/static_mesh_still.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

void checkArmAt(float time, const std::string& name) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedRuntime> arm = scene::buildSkinnedRuntime(scene::makeArmModel());
  ASSERT_TRUE(arm) << arm.error();
  Result<scene::PosedMesh> posed = scene::poseReference(*arm, size_t{0}, time);
  ASSERT_TRUE(posed) << posed.error();
  Result<scene::Bounds> bounds = scene::animationBounds(*arm, size_t{0});
  ASSERT_TRUE(bounds) << bounds.error();
  skinview::testing::StaticStill options;
  options.size = {320, 240};
  options.azimuthDegrees = 0.0f;
  options.elevationDegrees = 10.0f;
  options.framing = *bounds;
  auto picture = skinview::testing::renderStaticMesh(ctx->device, scene::toStaticMesh(*arm, *posed), options);
  ASSERT_TRUE(picture) << picture.error();
  skinview::testing::expectMatchesGolden(*picture, ctx->device, name);
}

}  // namespace

// The built-in arm, CPU-skinned by the reference skinner, framed on the whole flex.
TEST(ArmRender, OutstretchedMatchesTheGoldenImage) { checkArmAt(0.0f, "arm_t0"); }
TEST(ArmRender, HalfwayMatchesTheGoldenImage) { checkArmAt(0.8f, "arm_t0.8"); }
TEST(ArmRender, FlexedMatchesTheGoldenImage) { checkArmAt(2.0f, "arm_t2"); }
