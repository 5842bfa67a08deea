#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/render/camera.hpp"

using namespace skinview;

namespace {
// Projects the 8 corners and the sphere's extreme points; all must land in NDC.
void expectInsideFrustum(const scene::Bounds& b, float aspect, float azimuth, float elevation) {
  render::OrbitCamera cam = render::frameBounds(b, aspect, azimuth, elevation);
  glm::mat4 vp = cam.projection(aspect) * cam.view();
  const glm::vec3 c = b.center();
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
    for (glm::vec3 p : {corner, c}) {
      glm::vec4 clip = vp * glm::vec4(p, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      glm::vec3 ndc = glm::vec3(clip) / clip.w;
      EXPECT_LE(std::abs(ndc.x), 1.0f) << "azimuth " << azimuth << " aspect " << aspect;
      EXPECT_LE(std::abs(ndc.y), 1.0f) << "azimuth " << azimuth << " aspect " << aspect;
      EXPECT_GE(ndc.z, 0.0f);
      EXPECT_LE(ndc.z, 1.0f);
    }
  }
}
}  // namespace

TEST(FrameBounds, KeepsTheBoundsInsideTheViewForWideAndTallImages) {
  scene::Bounds b{{-1.0f, 0.0f, -0.5f}, {2.0f, 3.0f, 0.5f}};
  for (float aspect : {0.25f, 0.75f, 1.0f, 16.0f / 9.0f, 4.0f}) {
    for (float azimuth : {0.0f, 35.0f, 90.0f, 200.0f}) expectInsideFrustum(b, aspect, azimuth, 20.0f);
  }
  expectInsideFrustum(b, 1.5f, 0.0f, 89.5f);  // straight down
}

TEST(FrameBounds, FillsTheViewTightly) {
  scene::Bounds b{{-1.0f, -0.5f, -0.2f}, {1.0f, 0.5f, 0.2f}};
  for (float aspect : {0.5f, 1.0f, 2.5f}) {
    render::OrbitCamera cam = render::frameBounds(b, aspect, 20.0f, 15.0f, 40.0f, 1.0f);
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    float extent = 0.0f;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 corner{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
      glm::vec4 clip = vp * glm::vec4(corner, 1.0f);
      extent = std::max({extent, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
    }
    // Some corner touches the edge of the picture: no wasted border.
    EXPECT_NEAR(extent, 1.0f, 1e-3f) << "aspect " << aspect;
  }
}

TEST(OrbitCamera, EyeFollowsAzimuthAndElevation) {
  render::OrbitCamera cam;
  cam.distance = 2.0f;
  cam.azimuthDegrees = 90.0f;
  cam.elevationDegrees = 0.0f;
  EXPECT_NEAR(cam.eye().x, 2.0f, 1e-5f);
  EXPECT_NEAR(cam.eye().z, 0.0f, 1e-5f);
  cam.elevationDegrees = 90.0f;
  EXPECT_NEAR(cam.eye().y, 2.0f, 1e-5f);
}
