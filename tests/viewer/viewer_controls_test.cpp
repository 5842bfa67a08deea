// The viewer's controls: every key binding, drag / scroll maths, time
// stepping and looping, and the camera relative to render's framing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <vector>

#include "app/viewer/viewer_controls.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/camera.hpp"

using namespace skinview;
using namespace skinview::viewer;

namespace {

const scene::Bounds kBounds{{-1.0f, 0.0f, -0.5f}, {1.0f, 3.0f, 0.5f}};
constexpr Modifiers kNone{};
constexpr Modifiers kShift{true, false, false};

SceneFacts twoAnimations() {
  SceneFacts facts;
  facts.animations = {{"walk", 2.0}, {"wave", 1.0}, {"still", 0.0}};
  facts.weightsBones = {0, 2, 5};
  facts.gpuSkinningAvailable = true;
  return facts;
}

ViewerState pressed(Key key, Modifiers modifiers = {}, ViewerState state = initialViewerState(twoAnimations())) {
  EXPECT_TRUE(applyKey(state, key, modifiers, twoAnimations())) << keyName(key);
  return state;
}

// Where `point` lands in a window of `size` pixels (y down).
glm::vec2 windowPosition(const view::OrbitCamera& camera, glm::vec3 point, glm::vec2 size) {
  const glm::vec4 clip = camera.projection(size.x / size.y) * camera.view() * glm::vec4(point, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * size.x, (1.0f - ndc.y) * 0.5f * size.y};
}

}  // namespace

TEST(ViewerState, StartsWithRendersCameraAndTheFirstAnimation) {
  const ViewerState state = initialViewerState(twoAnimations());
  EXPECT_EQ(state.camera.azimuthDegrees, 20.0f);
  EXPECT_EQ(state.camera.elevationDegrees, 15.0f);
  EXPECT_EQ(state.camera.distanceFactor, 1.0f);
  EXPECT_EQ(state.camera.pan, glm::vec2(0.0f));
  EXPECT_EQ(state.animation, size_t{0});
  EXPECT_TRUE(state.playing);
  EXPECT_FALSE(initialViewerState(twoAnimations(), false).playing);
  EXPECT_FALSE(initialViewerState(SceneFacts{}).animation.has_value());
  EXPECT_EQ(skinningFor(state), render::SkinningPath::Cpu);
}

TEST(ViewerCamera, UntouchedStateIsRendersFramingExactly) {
  for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
    const view::OrbitCamera expected = view::frameBounds(kBounds, aspect, 20.0f, 15.0f, 40.0f);
    const view::OrbitCamera camera = cameraFor(initialViewerState(twoAnimations()), kBounds, aspect, 40.0f);
    EXPECT_EQ(camera.target, expected.target);
    EXPECT_EQ(camera.azimuthDegrees, expected.azimuthDegrees);
    EXPECT_EQ(camera.elevationDegrees, expected.elevationDegrees);
    EXPECT_EQ(camera.distance, expected.distance);
    EXPECT_EQ(camera.fovYDegrees, expected.fovYDegrees);
    EXPECT_EQ(camera.nearPlane, expected.nearPlane);
    EXPECT_EQ(camera.farPlane, expected.farPlane);
  }
}

TEST(ViewerKeys, EveryRowOfTheTableDoesItsAction) {
  const SceneFacts facts = twoAnimations();
  std::set<Action> actions;
  for (const KeyBinding& binding : keyBindings()) {
    actions.insert(binding.action);
    ViewerState expected = initialViewerState(facts);
    applyAction(expected, binding.action, facts);
    for (std::optional<Key> key : {std::optional<Key>(binding.key), binding.alternativeKey}) {
      if (!key) continue;
      ViewerState state = initialViewerState(facts);
      EXPECT_TRUE(applyKey(state, *key, Modifiers{binding.shift, false, false}, facts)) << binding.keys;
      EXPECT_TRUE(state == expected) << binding.description;
    }
  }
  EXPECT_EQ(actions.size(), keyBindings().size()) << "one row per action";
  EXPECT_EQ(helpLines().size(), keyBindings().size());
  EXPECT_NE(helpLines()[0].find("Space"), std::string::npos);
  EXPECT_NE(helpLines()[0].find("play / pause"), std::string::npos);
}

TEST(ViewerKeys, UnboundKeysChangeNothingAndModifiersFallBack) {
  ViewerState state = initialViewerState(twoAnimations());
  const ViewerState before = state;
  EXPECT_FALSE(applyKey(state, Key::Z, kNone, twoAnimations()));
  EXPECT_FALSE(applyKey(state, Key::F5, kShift, twoAnimations()));
  EXPECT_TRUE(state == before);
  EXPECT_TRUE(pressed(Key::B, kShift).skeleton);  // no Shift+B row: B's
  EXPECT_TRUE(pressed(Key::B, Modifiers{false, true, true}).skeleton);
}

TEST(ViewerKeys, TogglesAndRequests) {
  EXPECT_FALSE(pressed(Key::Space).playing);
  EXPECT_TRUE(pressed(Key::Space, kNone, pressed(Key::Space)).playing);
  const render::SceneLook look = lookFor(pressed(Key::G, kNone, pressed(Key::W, kNone, pressed(Key::B))),
                                         glm::vec4(0.5f));
  EXPECT_TRUE(look.skeleton && look.wireframe && look.grid);
  EXPECT_EQ(look.background, glm::vec4(0.5f));
  EXPECT_FALSE(lookFor(initialViewerState(twoAnimations()), glm::vec4(0.0f)).skeleton);
  EXPECT_TRUE(pressed(Key::P).bindPose);
  EXPECT_FALSE(animationFor(pressed(Key::P)).has_value());
  EXPECT_EQ(animationFor(pressed(Key::P, kNone, pressed(Key::P))), size_t{0});
  EXPECT_TRUE(pressed(Key::F12).screenshotRequested);
  EXPECT_TRUE(pressed(Key::F1).helpVisible);
  EXPECT_FALSE(pressed(Key::Tab).panelVisible);
  EXPECT_TRUE(pressed(Key::Escape).quitRequested);
  EXPECT_TRUE(pressed(Key::Q).quitRequested);
}

TEST(ViewerKeys, SkinningTogglesOnlyWhenTheGpuCanSkin) {
  const ViewerState gpu = pressed(Key::C);
  EXPECT_TRUE(gpu.gpuSkinning);
  EXPECT_EQ(skinningFor(gpu), render::SkinningPath::Gpu);
  EXPECT_TRUE(rendererSettingsDiffer(initialViewerState(twoAnimations()), gpu));
  EXPECT_FALSE(pressed(Key::C, kNone, gpu).gpuSkinning);
  SceneFacts cpuOnly = twoAnimations();
  cpuOnly.gpuSkinningAvailable = false;
  ViewerState state = initialViewerState(cpuOnly);
  applyKey(state, Key::C, kNone, cpuOnly);
  EXPECT_FALSE(state.gpuSkinning);
}

TEST(ViewerKeys, WeightsCycleThroughThePaletteBonesAndBackToOff) {
  ViewerState state = initialViewerState(twoAnimations());
  std::vector<std::optional<uint32_t>> seen;
  for (int i = 0; i < 4; ++i) {
    applyKey(state, Key::H, kNone, twoAnimations());
    seen.push_back(state.weightsBone);
  }
  EXPECT_EQ(seen, (std::vector<std::optional<uint32_t>>{0u, 2u, 5u, std::nullopt}));
  seen.clear();
  for (int i = 0; i < 4; ++i) {
    applyKey(state, Key::H, kShift, twoAnimations());
    seen.push_back(state.weightsBone);
  }
  EXPECT_EQ(seen, (std::vector<std::optional<uint32_t>>{5u, 2u, 0u, std::nullopt}));
  state.weightsBone = 3;  // chosen in the panel, no weights: its neighbours
  EXPECT_EQ(pressed(Key::H, kNone, state).weightsBone, 5u);
  EXPECT_EQ(pressed(Key::H, kShift, state).weightsBone, 2u);
  EXPECT_EQ(lookFor(state, glm::vec4(0.0f)).weightsBone, 3u);
}

TEST(ViewerKeys, PresetsAreRendersAndResetTheZoomAndPan) {
  const std::pair<Key, std::string_view> presets[] = {
      {Key::Digit1, "front"}, {Key::Digit2, "side"}, {Key::Digit3, "top"}, {Key::Digit4, "three-quarter"}};
  ViewerState moved = initialViewerState(twoAnimations());
  moved.camera = CameraState{-70.0f, 40.0f, 3.0f, glm::vec2(0.2f, -0.1f)};
  for (const auto& [key, name] : presets) {
    const ViewerState state = pressed(key, kNone, moved);
    const std::optional<view::CameraPreset> preset = view::findCameraPreset(name);
    ASSERT_TRUE(preset.has_value());
    EXPECT_EQ(state.camera.azimuthDegrees, preset->azimuthDegrees) << name;
    EXPECT_EQ(state.camera.elevationDegrees, preset->elevationDegrees) << name;
    EXPECT_EQ(state.camera.distanceFactor, 1.0f);
    EXPECT_EQ(state.camera.pan, glm::vec2(0.0f));
  }
  EXPECT_TRUE(pressed(Key::Digit0, kNone, moved).camera == CameraState{});
  EXPECT_TRUE(pressed(Key::R, kNone, moved).camera == CameraState{});
  EXPECT_FLOAT_EQ(pressed(Key::Plus).camera.distanceFactor, 1.0f / kZoomPerStep);
  EXPECT_FLOAT_EQ(pressed(Key::Minus).camera.distanceFactor, kZoomPerStep);
}

TEST(ViewerKeys, SpeedLadderFromAnEighthToEight) {
  ViewerState state = initialViewerState(twoAnimations());
  std::vector<double> speeds;
  for (int i = 0; i < 4; ++i) {
    applyKey(state, Key::Up, kNone, twoAnimations());
    speeds.push_back(playbackSpeed(state));
  }
  EXPECT_EQ(speeds, (std::vector<double>{2.0, 4.0, 8.0, 8.0}));
  speeds.clear();
  for (int i = 0; i < 7; ++i) {
    applyKey(state, Key::Down, kNone, twoAnimations());
    speeds.push_back(playbackSpeed(state));
  }
  EXPECT_EQ(speeds, (std::vector<double>{4.0, 2.0, 1.0, 0.5, 0.25, 0.125, 0.125}));
}

TEST(ViewerKeys, AnimationsCycleBothWaysFromZeroSeconds) {
  ViewerState state = initialViewerState(twoAnimations());
  state.seconds = 1.5;
  state.bindPose = true;
  state = pressed(Key::PageDown, kNone, state);
  EXPECT_EQ(state.animation, size_t{1});
  EXPECT_EQ(state.seconds, 0.0);
  EXPECT_FALSE(state.bindPose);
  EXPECT_EQ(pressed(Key::PageDown, kNone, pressed(Key::PageDown, kNone, state)).animation, size_t{0});
  EXPECT_EQ(pressed(Key::PageUp).animation, size_t{2});
  state.seconds = 0.7;
  EXPECT_EQ(pressed(Key::Home, kNone, state).seconds, 0.0);
  ViewerState none = initialViewerState(SceneFacts{});
  EXPECT_TRUE(applyKey(none, Key::PageDown, kNone, SceneFacts{}));
  EXPECT_FALSE(none.animation.has_value());
}

TEST(ViewerTime, StepsFramesAt30FpsAndPauses) {
  ViewerState state = pressed(Key::Right);
  EXPECT_FALSE(state.playing);
  EXPECT_DOUBLE_EQ(state.seconds, 1.0 / 30.0);
  state.seconds = 0.05;  // between frames 1 and 2
  EXPECT_DOUBLE_EQ(pressed(Key::Right, kNone, state).seconds, 2.0 / 30.0);
  EXPECT_DOUBLE_EQ(pressed(Key::Left, kNone, state).seconds, 1.0 / 30.0);
  state.seconds = 0.0;  // back from the first frame: the last before the loop's end (2 s)
  EXPECT_DOUBLE_EQ(pressed(Key::Left, kNone, state).seconds, 59.0 / 30.0);
  state.seconds = 59.0 / 30.0;
  EXPECT_DOUBLE_EQ(pressed(Key::Right, kNone, state).seconds, 0.0);
  state.seconds = 0.0;
  for (int i = 0; i < 30; ++i) state = pressed(Key::Right, kNone, state);
  EXPECT_NEAR(state.seconds, 1.0, 1e-12);  // no drift over steps
}

TEST(ViewerTime, PlaysAtSpeedAndLoops) {
  const SceneFacts facts = twoAnimations();
  ViewerState state = initialViewerState(facts);
  advanceTime(state, 2.5, facts);
  EXPECT_DOUBLE_EQ(state.seconds, 0.5);
  state.speedExponent = 1;
  advanceTime(state, 0.25, facts);
  EXPECT_DOUBLE_EQ(state.seconds, 1.0);
  advanceTime(state, -1.0, facts);
  advanceTime(state, std::nan(""), facts);
  EXPECT_DOUBLE_EQ(state.seconds, 1.0);
  state.playing = false;
  advanceTime(state, 0.3, facts);
  EXPECT_DOUBLE_EQ(state.seconds, 1.0);
  selectAnimation(state, 2, facts);  // a single pose: time stays at 0
  state.playing = true;
  advanceTime(state, 0.3, facts);
  EXPECT_EQ(state.seconds, 0.0);
}

TEST(ViewerTime, ManySmallStepsEqualOneLargeStep) {
  const SceneFacts facts = twoAnimations();
  for (int frames : {6000, 6030, 6071}) {  // 100 s (50 whole loops of 2 s), 100.5 s, 101.18 s
    ViewerState small = initialViewerState(facts), large = initialViewerState(facts);
    for (int i = 0; i < frames; ++i) advanceTime(small, 1.0 / 60.0, facts);
    advanceTime(large, frames / 60.0, facts);
    EXPECT_NEAR(small.seconds, large.seconds, 1e-9) << frames;
    EXPECT_EQ(static_cast<float>(small.seconds), static_cast<float>(large.seconds)) << frames;
  }
}

TEST(ViewerTime, ScrubbingClampsAndSelectingIgnoresBadIndices) {
  const SceneFacts facts = twoAnimations();
  ViewerState state = initialViewerState(facts);
  scrubTo(state, 5.0, facts);
  EXPECT_EQ(state.seconds, 2.0);
  scrubTo(state, -1.0, facts);
  EXPECT_EQ(state.seconds, 0.0);
  selectAnimation(state, 7, facts);
  EXPECT_EQ(state.animation, size_t{0});
  EXPECT_EQ(durationOf(state, facts), 2.0);
}

TEST(ViewerDrag, HalfTheWidthTurns180DegreesAndElevationIsClamped) {
  const ViewGeometry geometry{{800.0f, 600.0f}, kBounds, 40.0f};
  ViewerState state = initialViewerState(twoAnimations());
  applyDrag(state, MouseButton::Left, kNone, {400.0f, 0.0f}, geometry);
  EXPECT_NEAR(state.camera.azimuthDegrees, -160.0f, 1e-4f);  // 20 - 180, as if grabbing the model
  applyDrag(state, MouseButton::Left, kNone, {0.0f, 600.0f / 18.0f}, geometry);
  EXPECT_NEAR(state.camera.elevationDegrees, 25.0f, 1e-4f);  // dragging down looks from higher
  applyDrag(state, MouseButton::Left, kNone, {0.0f, 600.0f}, geometry);
  EXPECT_EQ(state.camera.elevationDegrees, kMaxOrbitElevation);
  applyDrag(state, MouseButton::Left, kNone, {0.0f, -1200.0f}, geometry);
  EXPECT_EQ(state.camera.elevationDegrees, -kMaxOrbitElevation);
  const ViewerState before = state;
  applyDrag(state, MouseButton::Left, kNone, {50.0f, 50.0f}, ViewGeometry{{0.0f, 0.0f}, kBounds, 40.0f});
  EXPECT_TRUE(state == before) << "a minimised window";
}

TEST(ViewerDrag, PanningKeepsThePointUnderTheCursorAndTheDepths) {
  const ViewGeometry geometry{{800.0f, 600.0f}, kBounds, 40.0f};
  const float aspect = 800.0f / 600.0f;
  for (Modifiers modifiers : {kNone, kShift}) {
    ViewerState state = initialViewerState(twoAnimations());
    state.camera.distanceFactor = 0.7f;
    const MouseButton button = modifiers.shift ? MouseButton::Left : MouseButton::Middle;
    const view::OrbitCamera before = cameraFor(state, kBounds, aspect, 40.0f);
    applyDrag(state, button, modifiers, {30.0f, -20.0f}, geometry);
    const view::OrbitCamera after = cameraFor(state, kBounds, aspect, 40.0f);
    const glm::vec3 moved = after.target - before.target;
    EXPECT_GT(glm::length(moved), 0.0f);
    EXPECT_NEAR(glm::dot(moved, glm::normalize(before.eye() - before.target)), 0.0f, 1e-5f);
    EXPECT_EQ(after.distance, before.distance);
    EXPECT_EQ(after.nearPlane, before.nearPlane);
    const glm::vec2 start = windowPosition(before, before.target, geometry.windowSize);
    const glm::vec2 end = windowPosition(after, before.target, geometry.windowSize);
    EXPECT_NEAR(end.x - start.x, 30.0f, 1e-2f);
    EXPECT_NEAR(end.y - start.y, -20.0f, 1e-2f);
  }
}

TEST(ViewerDrag, RightDragAndWheelZoomWithinLimits) {
  const ViewGeometry geometry{{800.0f, 600.0f}, kBounds, 40.0f};
  ViewerState state = initialViewerState(twoAnimations());
  applyDrag(state, MouseButton::Right, kNone, {0.0f, 600.0f}, geometry);
  EXPECT_FLOAT_EQ(state.camera.distanceFactor, 4.0f);
  applyDrag(state, MouseButton::Right, kNone, {0.0f, -300.0f}, geometry);
  EXPECT_FLOAT_EQ(state.camera.distanceFactor, 2.0f);
  applyScroll(state, 1.0f);
  EXPECT_FLOAT_EQ(state.camera.distanceFactor, 2.0f / 1.1f);
  applyScroll(state, 1000.0f);
  EXPECT_EQ(state.camera.distanceFactor, kMinDistanceFactor);
  applyScroll(state, -1000.0f);
  EXPECT_EQ(state.camera.distanceFactor, kMaxDistanceFactor);
  applyScroll(state, std::nanf(""));
  EXPECT_EQ(state.camera.distanceFactor, kMaxDistanceFactor);
}

TEST(ViewerCamera, ZoomScalesTheFramingDistanceAndKeepsValidPlanes) {
  const view::OrbitCamera framed = view::frameBounds(kBounds, 1.5f, 20.0f, 15.0f, 40.0f);
  for (float factor : {kMinDistanceFactor, 0.3f, 2.0f, kMaxDistanceFactor}) {
    ViewerState state = initialViewerState(twoAnimations());
    state.camera.distanceFactor = factor;
    const view::OrbitCamera camera = cameraFor(state, kBounds, 1.5f, 40.0f);
    EXPECT_FLOAT_EQ(camera.distance, framed.distance * factor);
    EXPECT_GE(camera.nearPlane, camera.distance * 0.001f * 0.999f);
    EXPECT_GT(camera.farPlane, camera.nearPlane);
    // Every corner stays before the far plane, and behind the near one when
    // the camera is outside the box.
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner{(i & 1) ? kBounds.max.x : kBounds.min.x, (i & 2) ? kBounds.max.y : kBounds.min.y,
                             (i & 4) ? kBounds.max.z : kBounds.min.z};
      const float depth = -(camera.view() * glm::vec4(corner, 1.0f)).z;
      EXPECT_LE(depth, camera.farPlane) << "factor " << factor;
      if (factor >= 1.0f) {
        EXPECT_GE(depth, camera.nearPlane) << "factor " << factor;
      }
    }
  }
}

TEST(ViewerKeys, NamesRoundTripForEveryKey) {
  for (int k = static_cast<int>(Key::Space); k <= static_cast<int>(Key::Z); ++k) {
    const Key key = static_cast<Key>(k);
    EXPECT_EQ(keyFromName(keyName(key)), key) << keyName(key);
  }
  EXPECT_EQ(keyFromName("F12"), Key::F12);
  EXPECT_EQ(keyFromName("esc"), Key::Escape);
  EXPECT_EQ(keyFromName("7"), Key::Digit7);
  EXPECT_EQ(digitKey(3), Key::Digit3);
  EXPECT_EQ(letterKey('W'), Key::W);
  EXPECT_FALSE(keyFromName("f13").has_value());
  EXPECT_FALSE(keyFromName("").has_value());
  EXPECT_NE(keyNameList().find("pagedown"), std::string::npos);
  EXPECT_EQ(mouseButtonFromName("middle"), MouseButton::Middle);
  EXPECT_FALSE(mouseButtonFromName("Left").has_value());
}

TEST(ViewerDrag, TrackerTurnsPressMoveReleaseIntoDrags) {
  DragTracker tracker;
  EXPECT_FALSE(tracker.move({5.0f, 5.0f}).has_value());
  tracker.press(MouseButton::Left, {10.0f, 10.0f}, kShift);
  tracker.press(MouseButton::Right, {10.0f, 10.0f}, kNone);  // ignored during the drag
  std::optional<DragTracker::Drag> drag = tracker.move({15.0f, 8.0f});
  ASSERT_TRUE(drag.has_value());
  EXPECT_EQ(drag->button, MouseButton::Left);
  EXPECT_TRUE(drag->modifiers.shift);
  EXPECT_EQ(drag->deltaPixels, glm::vec2(5.0f, -2.0f));
  EXPECT_FALSE(tracker.release(MouseButton::Right, {20.0f, 8.0f}).has_value());
  EXPECT_TRUE(tracker.dragging());
  drag = tracker.release(MouseButton::Left, {20.0f, 8.0f});
  ASSERT_TRUE(drag.has_value());
  EXPECT_EQ(drag->deltaPixels, glm::vec2(5.0f, 0.0f));
  EXPECT_FALSE(tracker.dragging());
}

TEST(ViewerScene, FactsOfTheArmAndDrops) {
  Result<scene::SkinnedRuntime> arm = scene::buildSkinnedRuntime(scene::makeArmModel());
  ASSERT_TRUE(arm.ok()) << arm.error();
  const SceneFacts facts = sceneFactsFor(*arm, true);
  ASSERT_EQ(facts.animations.size(), arm->animations.size());
  EXPECT_EQ(facts.animations[0].name, arm->animations[0].name);
  EXPECT_EQ(facts.animations[0].durationSeconds, static_cast<double>(arm->animations[0].duration));
  EXPECT_EQ(facts.weightsBones.size(), arm->skeleton.boneCount());  // native: one palette entry per bone
  EXPECT_TRUE(std::is_sorted(facts.weightsBones.begin(), facts.weightsBones.end()));
  EXPECT_EQ(facts.boneNames, arm->skeleton.names);
  ViewerState state = initialViewerState(facts);
  const std::vector<std::filesystem::path> dropped{"a.glb", "b.glb"};
  applyDrop(state, dropped);
  EXPECT_EQ(state.reloadModel, std::filesystem::path("a.glb"));
}
