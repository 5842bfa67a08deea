#pragma once
// The interactive viewer's state and what inputs do to it: pure and
// deterministic (no GLFW, no Vulkan), so that the window, `--script` replays
// and the unit tests drive exactly the same logic. The window maps GLFW keys
// and buttons to Key and MouseButton, calls apply*() and advanceTime(), draws
// with cameraFor() and lookFor(), and acts on (then clears) the requests.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/scene_renderer.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/camera.hpp"

namespace skinview::viewer {

// Abstract keys. Letters and digits are the keys' own (US layout), whatever
// the shift state; Plus and Minus are the zoom keys (the window maps both
// '=' / '+' and keypad + to Plus, '-' and keypad - to Minus).
enum class Key {
  Space, Left, Right, Up, Down, PageUp, PageDown, Home, End, Tab, Escape, Enter, Backspace, Plus, Minus,
  F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
  Digit0, Digit1, Digit2, Digit3, Digit4, Digit5, Digit6, Digit7, Digit8, Digit9,
  A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
};
// The digit key of `digit` (0 to 9), the letter key of `letter` ('a'..'z' or 'A'..'Z').
Key digitKey(int digit);
Key letterKey(char letter);

// Script and help names: "space", "left", "pageup", "f12", "0".."9", "a".."z",
// "plus", "minus" (keyFromName is case-insensitive and also takes "esc").
std::optional<Key> keyFromName(std::string_view name);
std::string_view keyName(Key key);
// Every valid name, compressed for messages: "space, left, ..., f1-f12, 0-9, a-z".
std::string keyNameList();

struct Modifiers {
  bool shift = false;
  bool control = false;
  bool alt = false;
  bool operator==(const Modifiers&) const = default;
};

enum class MouseButton { Left, Middle, Right };
std::optional<MouseButton> mouseButtonFromName(std::string_view name);  // "left", "middle", "right"

// What the viewer knows of the loaded model.
struct AnimationFacts {
  std::string name;
  double durationSeconds = 0.0;
};
struct SceneFacts {
  std::vector<AnimationFacts> animations;
  // The skeleton bones (indices, ascending) that H cycles the weights heat
  // map through: the bones of the skinning palette, the ones with weights.
  std::vector<uint32_t> weightsBones;
  std::vector<std::string> boneNames;  // by skeleton bone index
  bool gpuSkinningAvailable = false;   // a vs_1_1 shader can skin this model
};
SceneFacts sceneFactsFor(const scene::SkinnedRuntime& runtime, bool gpuSkinningAvailable);

// The camera relative to the automatic framing of `skinview render`.
struct CameraState {
  float azimuthDegrees = 20.0f;    // about +y from +z toward +x (render's default)
  float elevationDegrees = 15.0f;  // above the ground; mouse orbiting keeps it in +-kMaxOrbitElevation
  float distanceFactor = 1.0f;     // times the framing distance: < 1 closer; kMinDistanceFactor..kMaxDistanceFactor
  glm::vec2 pan{0.0f};  // target offset along the camera's right and up, in framing radii (bounds.radius())
  bool operator==(const CameraState&) const = default;
};
inline constexpr float kMaxOrbitElevation = 89.9f;
inline constexpr float kMinDistanceFactor = 0.05f;
inline constexpr float kMaxDistanceFactor = 20.0f;
inline constexpr float kZoomPerStep = 1.1f;             // one wheel step or one Plus / Minus
inline constexpr double kStepFramesPerSecond = 30.0;    // Left / Right step frames of this rate
inline constexpr int kMinSpeedExponent = -3;            // speeds 1/8 ..
inline constexpr int kMaxSpeedExponent = 3;             // .. 8

struct ViewerState {
  CameraState camera;
  // Time. `animation` is empty only when the model has none.
  std::optional<size_t> animation;
  double seconds = 0.0;  // into the animation, in [0, duration] (playing wraps into [0, duration))
  bool playing = true;
  int speedExponent = 0;  // playback speed 2^speedExponent, kMinSpeedExponent..kMaxSpeedExponent
  // Toggles.
  bool skeleton = false;
  bool wireframe = false;
  bool grid = false;
  bool bindPose = false;
  std::optional<uint32_t> weightsBone;  // skeleton bone index (SceneLook::weightsBone)
  bool gpuSkinning = false;
  bool helpVisible = false;
  bool panelVisible = true;
  // Requests the window acts on, then clears.
  bool screenshotRequested = false;
  bool recordingToggleRequested = false;  // F9: start or stop a recording
  bool quitRequested = false;
  std::optional<std::filesystem::path> reloadModel;  // a dropped file
  // Exact comparison: the window redraws a paused view only when it changed.
  bool operator==(const ViewerState&) const = default;
};

// The untouched state: render's camera and toggles, the first animation (if
// any) at 0 s, playing or paused, CPU skinning.
ViewerState initialViewerState(const SceneFacts& facts, bool playing = true);

double playbackSpeed(const ViewerState& state);  // 2^speedExponent
// The animation to pose (nullopt: the bind pose), as SceneRenderer::prepareFrame takes it.
std::optional<size_t> animationFor(const ViewerState& state);
double durationOf(const ViewerState& state, const SceneFacts& facts);  // 0 without an animation

// The keys, one row per action, in the order the help overlay (F1) prints
// them. A row with modifier "Shift" needs Shift; the other rows act with or
// without modifiers, except that Shift+H is its own row.
enum class Action {
  TogglePlay, StepBack, StepForward, SpeedUp, SpeedDown, PreviousAnimation, NextAnimation, Rewind,
  FrontView, SideView, TopView, ThreeQuarterView, ResetCamera, ZoomIn, ZoomOut,
  ToggleSkeleton, ToggleWireframe, ToggleGrid, ToggleBindPose, NextWeightsBone, PreviousWeightsBone,
  ToggleSkinning, Screenshot, ToggleRecording, ToggleHelp, TogglePanel, Quit,
};
struct KeyBinding {
  std::string_view keys;      // as printed: "Space", "0 or R"
  std::string_view modifier;  // "" or "Shift"
  std::string_view description;
  Action action;
  Key key;
  std::optional<Key> alternativeKey;
  bool shift = false;  // the row needs Shift
};
std::span<const KeyBinding> keyBindings();
// The table as aligned text lines, for the help overlay: "Shift+H   previous weights bone".
std::vector<std::string> helpLines();

// Does the row's action; returns false (state unchanged) for an unbound key.
bool applyKey(ViewerState& state, Key key, Modifiers modifiers, const SceneFacts& facts);
void applyAction(ViewerState& state, Action action, const SceneFacts& facts);

// Where the picture is: the window's size in pixels and the framing the
// camera is relative to (the same bounds and fov as cameraFor).
struct ViewGeometry {
  glm::vec2 windowSize{1280.0f, 720.0f};
  scene::Bounds framingBounds;
  float fovYDegrees = 40.0f;
};

// A mouse drag by `deltaPixels` (window pixels, y down). Left: orbit, as if
// grabbing the model (a window width of horizontal drag is 360 degrees of
// azimuth, dragging right lowers it; a window height is 180 degrees of
// elevation, dragging down raises it, clamped to +-kMaxOrbitElevation).
// Middle, or Shift+left: pan so that the point under the cursor at the
// target's depth follows it. Right: zoom, dragging down moves away, a window
// height of drag multiplies the distance by 4.
void applyDrag(ViewerState& state, MouseButton button, Modifiers modifiers, glm::vec2 deltaPixels,
               const ViewGeometry& geometry);
// Zooms by kZoomPerStep per wheel step, toward the model for positive steps.
void applyScroll(ViewerState& state, float wheelSteps);
// A dropped file (the first of several) becomes reloadModel.
void applyDrop(ViewerState& state, std::span<const std::filesystem::path> paths);

// Plays `dtSeconds` of wall (or script) time at the playback speed when
// playing, looping: the time wraps into [0, duration) (within 1e-9 s of the
// end is the start, so that many small steps land where one large one does).
// Non-positive or non-finite steps do nothing.
void advanceTime(ViewerState& state, double dtSeconds, const SceneFacts& facts);
// The timeline: `seconds` clamped to [0, duration].
void scrubTo(ViewerState& state, double seconds, const SceneFacts& facts);
// The animation list: another animation (ignored when out of range), from 0 s.
void selectAnimation(ViewerState& state, size_t animation, const SceneFacts& facts);

// frameBounds(framingBounds, aspect, azimuth, elevation, fov), then the
// distance times distanceFactor (near and far planes follow, the near plane
// at least 1/1000 of the distance) and the target moved by the pan in the
// camera's right / up directions. The untouched state gives frameBounds'
// camera exactly, as `skinview render` does.
view::OrbitCamera cameraFor(const ViewerState& state, const scene::Bounds& framingBounds, float aspect,
                              float fovYDegrees);
render::SceneLook lookFor(const ViewerState& state, glm::vec4 background);
render::SkinningPath skinningFor(const ViewerState& state);
// Whether going from `before` to `after` needs a new SceneRenderer (its look
// and skinning path are fixed when it is made).
bool rendererSettingsDiffer(const ViewerState& before, const ViewerState& after);

// Turns press / move / release events into drags of the first button pressed.
class DragTracker {
 public:
  struct Drag {
    MouseButton button;
    Modifiers modifiers;  // those held when the button went down
    glm::vec2 deltaPixels;
  };
  void press(MouseButton button, glm::vec2 position, Modifiers modifiers);
  // The motion since the last press or move while a button is down.
  std::optional<Drag> move(glm::vec2 position);
  // The last motion (to where the button came up) when it is the dragging button.
  std::optional<Drag> release(MouseButton button, glm::vec2 position);
  bool dragging() const { return button_.has_value(); }

 private:
  std::optional<MouseButton> button_;
  Modifiers modifiers_;
  glm::vec2 last_{0.0f};
};

}  // namespace skinview::viewer
