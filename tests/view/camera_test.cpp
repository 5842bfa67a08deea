#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/view/camera.hpp"

using namespace skinview;

namespace {
// Projects the 8 corners and the sphere's extreme points; all must land in NDC.
void expectInsideFrustum(const scene::Bounds& b, float aspect, float azimuth, float elevation) {
  view::OrbitCamera cam = view::frameBounds(b, aspect, azimuth, elevation);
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
    view::OrbitCamera cam = view::frameBounds(b, aspect, 20.0f, 15.0f, 40.0f, 1.0f);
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
  view::OrbitCamera cam;
  cam.distance = 2.0f;
  cam.azimuthDegrees = 90.0f;
  cam.elevationDegrees = 0.0f;
  EXPECT_NEAR(cam.eye().x, 2.0f, 1e-5f);
  EXPECT_NEAR(cam.eye().z, 0.0f, 1e-5f);
  cam.elevationDegrees = 90.0f;
  EXPECT_NEAR(cam.eye().y, 2.0f, 1e-5f);
}

// The camera's up vector is the derivative of the eye position by elevation:
// below the poles it gives exactly lookAt with +y up; at the poles it stays
// defined and keeps the azimuth's orientation.
TEST(OrbitCameraView, MatchesYUpBelowThePolesAndStaysDefinedAtThem) {
  for (float azimuth : {0.0f, 35.0f, 120.0f, -90.0f}) {
    for (float elevation : {-80.0f, -10.0f, 0.0f, 45.0f, 89.0f}) {
      view::OrbitCamera cam;
      cam.azimuthDegrees = azimuth;
      cam.elevationDegrees = elevation;
      const glm::mat4 yUp = glm::lookAt(cam.eye(), cam.target, glm::vec3(0, 1, 0));
      const glm::mat4 view = cam.view();
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(view[c][r], yUp[c][r], 1e-4f) << azimuth << " " << elevation;
      }
    }
    for (float pole : {90.0f, -90.0f}) {
      view::OrbitCamera cam;
      cam.azimuthDegrees = azimuth;
      cam.elevationDegrees = pole;
      const glm::mat4 view = cam.view();
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(view[c][r])) << azimuth << " " << pole;
      }
      // The target is straight ahead, on the view axis.
      const glm::vec4 t = view * glm::vec4(cam.target, 1.0f);
      EXPECT_NEAR(t.x, 0.0f, 1e-4f);
      EXPECT_NEAR(t.y, 0.0f, 1e-4f);
      EXPECT_NEAR(t.z, -cam.distance, 1e-4f);
    }
  }
  // Top view from azimuth 0: +x is to the right and -z up in the image.
  view::OrbitCamera top;
  top.azimuthDegrees = 0.0f;
  top.elevationDegrees = 90.0f;
  const glm::mat4 view = top.view();
  EXPECT_NEAR((view * glm::vec4(1, 0, 0, 0)).x, 1.0f, 1e-5f);
  EXPECT_NEAR((view * glm::vec4(0, 0, -1, 0)).y, 1.0f, 1e-5f);
}

TEST(FrameBoundsOrbit, KeepsTheBoundsInsideAtEveryAzimuthWithOneDistance) {
  const scene::Bounds b{{-2.0f, 0.0f, -0.3f}, {2.0f, 1.0f, 0.3f}};  // long in x: the distance depends on azimuth
  std::vector<float> azimuths;
  for (int i = 0; i < 12; ++i) azimuths.push_back(15.0f + 30.0f * static_cast<float>(i));
  const float aspect = 4.0f / 3.0f;
  const view::OrbitCamera orbit = view::frameBoundsOrbit(b, aspect, azimuths, 20.0f, 40.0f);
  EXPECT_EQ(orbit.azimuthDegrees, 15.0f);
  float largest = 0.0f, smallest = 1e9f;
  for (float azimuth : azimuths) {
    const float d = view::frameBounds(b, aspect, azimuth, 20.0f, 40.0f).distance;
    largest = std::max(largest, d);
    smallest = std::min(smallest, d);
    view::OrbitCamera cam = orbit;
    cam.azimuthDegrees = azimuth;
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
      const glm::vec4 clip = vp * glm::vec4(corner, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      EXPECT_LE(std::abs(clip.x / clip.w), 1.0f) << azimuth;
      EXPECT_LE(std::abs(clip.y / clip.w), 1.0f) << azimuth;
      EXPECT_GE(clip.z / clip.w, 0.0f) << azimuth;
      EXPECT_LE(clip.z / clip.w, 1.0f) << azimuth;
    }
  }
  EXPECT_FLOAT_EQ(orbit.distance, largest);
  EXPECT_LT(smallest, largest * 0.98f);  // the case does exercise the maximum
}

TEST(AimCamera, UsesTheGivenDistanceAndKeepsTheBoxBetweenThePlanes) {
  const scene::Bounds b{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};
  const view::OrbitCamera far = view::aimCamera(b, 30.0f, 10.0f, 10.0f, 50.0f);
  EXPECT_EQ(far.distance, 10.0f);
  EXPECT_EQ(far.fovYDegrees, 50.0f);
  EXPECT_LT(far.nearPlane, 10.0f - std::sqrt(3.0f));
  EXPECT_GT(far.farPlane, 10.0f + std::sqrt(3.0f));
  const view::OrbitCamera inside = view::aimCamera(b, 0.0f, 0.0f, 0.5f, 40.0f);  // inside the box
  EXPECT_GT(inside.nearPlane, 0.0f);
  EXPECT_LE(inside.nearPlane, 0.5f * 0.001f + 1e-7f);
}

TEST(IncludeInDepthRange, WidensThePlanesToCoverAnotherBoxAndNeverNarrows) {
  const scene::Bounds model{{-0.5f, 0.0f, -0.5f}, {0.5f, 2.0f, 0.5f}};
  view::OrbitCamera cam = view::frameBounds(model, 1.0f, 20.0f, 15.0f);
  const float nearBefore = cam.nearPlane, farBefore = cam.farPlane;
  const scene::Bounds floor{{-6.0f, 0.0f, -6.0f}, {6.0f, 0.0f, 6.0f}};
  view::includeInDepthRange(cam, floor);
  EXPECT_LE(cam.nearPlane, nearBefore);
  EXPECT_GT(cam.farPlane, farBefore);
  const glm::mat4 view = cam.view();
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{(i & 1) ? floor.max.x : floor.min.x, 0.0f, (i & 4) ? floor.max.z : floor.min.z};
    const float depth = -(view * glm::vec4(corner, 1.0f)).z;
    if (depth > cam.distance * 0.001f) {
      EXPECT_GE(depth, cam.nearPlane);
    }
    EXPECT_LE(depth, cam.farPlane);
  }
  view::OrbitCamera again = cam;
  view::includeInDepthRange(again, model);  // already inside: unchanged
  EXPECT_EQ(again.nearPlane, cam.nearPlane);
  EXPECT_EQ(again.farPlane, cam.farPlane);
}

TEST(CameraPresets, NameTheDocumentedViewpoints) {
  const auto expect = [](const char* name, float azimuth, float elevation) {
    const std::optional<view::CameraPreset> p = view::findCameraPreset(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(p->azimuthDegrees, azimuth) << name;
    EXPECT_EQ(p->elevationDegrees, elevation) << name;
  };
  expect("front", 0.0f, 0.0f);
  expect("side", 90.0f, 0.0f);
  expect("top", 0.0f, 90.0f);
  expect("three-quarter", 35.0f, 20.0f);
  expect("back", 180.0f, 0.0f);
  EXPECT_FALSE(view::findCameraPreset("Front"));
  EXPECT_FALSE(view::findCameraPreset(""));
  EXPECT_GE(view::cameraPresets().size(), 4u);
}
