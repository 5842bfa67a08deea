#include "app/viewer/viewer_controls.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace skinview::viewer {
namespace {

struct NamedKey {
  std::string_view name;
  Key key;
};

// Every key with its script name; digits and letters are added by index.
constexpr NamedKey kNamedKeys[] = {
    {"space", Key::Space}, {"left", Key::Left}, {"right", Key::Right}, {"up", Key::Up}, {"down", Key::Down},
    {"pageup", Key::PageUp}, {"pagedown", Key::PageDown}, {"home", Key::Home}, {"end", Key::End},
    {"tab", Key::Tab}, {"escape", Key::Escape}, {"enter", Key::Enter}, {"backspace", Key::Backspace},
    {"plus", Key::Plus}, {"minus", Key::Minus}, {"f1", Key::F1}, {"f2", Key::F2}, {"f3", Key::F3},
    {"f4", Key::F4}, {"f5", Key::F5}, {"f6", Key::F6}, {"f7", Key::F7}, {"f8", Key::F8}, {"f9", Key::F9},
    {"f10", Key::F10}, {"f11", Key::F11}, {"f12", Key::F12},
};
constexpr std::string_view kDigitNames[] = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
constexpr std::string_view kLetterNames[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m",
                                             "n", "o", "p", "q", "r", "s", "t", "u", "v", "w", "x", "y", "z"};

int offsetFrom(Key key, Key first) { return static_cast<int>(key) - static_cast<int>(first); }

constexpr KeyBinding kBindings[] = {
    {"Space", "", "play / pause", Action::TogglePlay, Key::Space, std::nullopt, false},
    {"Left", "", "one frame back (30 fps), pauses", Action::StepBack, Key::Left, std::nullopt, false},
    {"Right", "", "one frame forward (30 fps), pauses", Action::StepForward, Key::Right, std::nullopt, false},
    {"Up", "", "faster (x2, up to 8)", Action::SpeedUp, Key::Up, std::nullopt, false},
    {"Down", "", "slower (/2, down to 1/8)", Action::SpeedDown, Key::Down, std::nullopt, false},
    {"PageUp", "", "previous animation, from 0 s", Action::PreviousAnimation, Key::PageUp, std::nullopt, false},
    {"PageDown", "", "next animation, from 0 s", Action::NextAnimation, Key::PageDown, std::nullopt, false},
    {"Home", "", "back to 0 s", Action::Rewind, Key::Home, std::nullopt, false},
    {"1", "", "front view", Action::FrontView, Key::Digit1, std::nullopt, false},
    {"2", "", "side view", Action::SideView, Key::Digit2, std::nullopt, false},
    {"3", "", "top view", Action::TopView, Key::Digit3, std::nullopt, false},
    {"4", "", "three-quarter view", Action::ThreeQuarterView, Key::Digit4, std::nullopt, false},
    {"0 or R", "", "reset the camera", Action::ResetCamera, Key::Digit0, Key::R, false},
    {"+", "", "zoom in", Action::ZoomIn, Key::Plus, std::nullopt, false},
    {"-", "", "zoom out", Action::ZoomOut, Key::Minus, std::nullopt, false},
    {"B", "", "skeleton", Action::ToggleSkeleton, Key::B, std::nullopt, false},
    {"W", "", "wireframe", Action::ToggleWireframe, Key::W, std::nullopt, false},
    {"G", "", "ground grid", Action::ToggleGrid, Key::G, std::nullopt, false},
    {"P", "", "bind pose", Action::ToggleBindPose, Key::P, std::nullopt, false},
    {"H", "", "weights heat map: next bone (then off)", Action::NextWeightsBone, Key::H, std::nullopt, false},
    {"H", "Shift", "weights heat map: previous bone", Action::PreviousWeightsBone, Key::H, std::nullopt, true},
    {"C", "", "CPU / GPU skinning (if a shader can)", Action::ToggleSkinning, Key::C, std::nullopt, false},
    {"F12", "", "screenshot (PNG)", Action::Screenshot, Key::F12, std::nullopt, false},
    {"F9", "", "record a video: start / stop (--record-format)", Action::ToggleRecording, Key::F9, std::nullopt, false},
    {"F1", "", "this help", Action::ToggleHelp, Key::F1, std::nullopt, false},
    {"Tab", "", "the panel", Action::TogglePanel, Key::Tab, std::nullopt, false},
    {"Escape or Q", "", "quit", Action::Quit, Key::Escape, Key::Q, false},
};

bool bindsKey(const KeyBinding& binding, Key key) {
  return binding.key == key || (binding.alternativeKey && *binding.alternativeKey == key);
}

const KeyBinding* findBinding(Key key, bool shift) {
  for (const KeyBinding& binding : kBindings) {
    if (bindsKey(binding, key) && binding.shift == shift) return &binding;
  }
  return nullptr;
}

void clampDistanceFactor(CameraState& camera) {
  camera.distanceFactor = std::clamp(camera.distanceFactor, kMinDistanceFactor, kMaxDistanceFactor);
}

void zoomBySteps(ViewerState& state, float steps) {
  state.camera.distanceFactor /= std::pow(kZoomPerStep, steps);
  clampDistanceFactor(state.camera);
}

// A preset's angles, with the framing distance and no pan.
void usePreset(ViewerState& state, std::string_view name) {
  const std::optional<view::CameraPreset> preset = view::findCameraPreset(name);
  if (!preset) return;
  state.camera = CameraState{};
  state.camera.azimuthDegrees = preset->azimuthDegrees;
  state.camera.elevationDegrees = preset->elevationDegrees;
}

// Frames are n / kStepFramesPerSecond for n = 0 .. last < duration (the end
// of a loop is its frame 0). A time between frames steps to the neighbour
// on that side.
void stepFrame(ViewerState& state, int direction, const SceneFacts& facts) {
  state.playing = false;
  const double duration = durationOf(state, facts);
  if (!(duration > 0.0)) {
    state.seconds = 0.0;
    return;
  }
  const double frames = state.seconds * kStepFramesPerSecond;
  const double nearest = std::round(frames);
  const bool onFrame = std::abs(frames - nearest) < 1e-6;
  double frame = onFrame ? nearest : std::floor(frames);
  if (direction > 0) frame += 1.0;
  else if (onFrame) frame -= 1.0;
  const double frameCount = std::max(1.0, std::ceil(duration * kStepFramesPerSecond - 1e-6));
  if (frame >= frameCount) frame = 0.0;
  if (frame < 0.0) frame = frameCount - 1.0;
  state.seconds = frame / kStepFramesPerSecond;
}

void changeAnimation(ViewerState& state, int direction, const SceneFacts& facts) {
  const size_t count = facts.animations.size();
  if (count == 0) return;
  const size_t current = state.animation.value_or(0) % count;
  selectAnimation(state, direction > 0 ? (current + 1) % count : (current + count - 1) % count, facts);
}

void cycleWeightsBone(ViewerState& state, int direction, const SceneFacts& facts) {
  const std::vector<uint32_t>& bones = facts.weightsBones;
  if (bones.empty()) {
    state.weightsBone.reset();
    return;
  }
  if (!state.weightsBone) {
    state.weightsBone = direction > 0 ? bones.front() : bones.back();
    return;
  }
  const uint32_t current = *state.weightsBone;
  if (direction > 0) {
    const auto next = std::upper_bound(bones.begin(), bones.end(), current);
    state.weightsBone = next == bones.end() ? std::nullopt : std::optional<uint32_t>(*next);
  } else {
    const auto notBefore = std::lower_bound(bones.begin(), bones.end(), current);
    state.weightsBone = notBefore == bones.begin() ? std::nullopt : std::optional<uint32_t>(*(notBefore - 1));
  }
}

}  // namespace

Key digitKey(int digit) { return static_cast<Key>(static_cast<int>(Key::Digit0) + std::clamp(digit, 0, 9)); }

Key letterKey(char letter) {
  const int index = std::tolower(static_cast<unsigned char>(letter)) - 'a';
  return static_cast<Key>(static_cast<int>(Key::A) + std::clamp(index, 0, 25));
}

std::optional<Key> keyFromName(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "esc") return Key::Escape;
  for (const NamedKey& named : kNamedKeys) {
    if (named.name == lower) return named.key;
  }
  if (lower.size() == 1 && lower[0] >= '0' && lower[0] <= '9') return digitKey(lower[0] - '0');
  if (lower.size() == 1 && lower[0] >= 'a' && lower[0] <= 'z') return letterKey(lower[0]);
  return std::nullopt;
}

std::string_view keyName(Key key) {
  if (key >= Key::Digit0 && key <= Key::Digit9) return kDigitNames[offsetFrom(key, Key::Digit0)];
  if (key >= Key::A && key <= Key::Z) return kLetterNames[offsetFrom(key, Key::A)];
  for (const NamedKey& named : kNamedKeys) {
    if (named.key == key) return named.name;
  }
  return "?";
}

std::string keyNameList() {
  std::string list;
  for (const NamedKey& named : kNamedKeys) {
    if (named.key >= Key::F1 && named.key <= Key::F12) continue;
    list += std::string(named.name) + ", ";
  }
  return list + "esc, f1-f12, 0-9, a-z";
}

std::optional<MouseButton> mouseButtonFromName(std::string_view name) {
  if (name == "left") return MouseButton::Left;
  if (name == "middle") return MouseButton::Middle;
  if (name == "right") return MouseButton::Right;
  return std::nullopt;
}

SceneFacts sceneFactsFor(const scene::SkinnedRuntime& runtime, bool gpuSkinningAvailable) {
  SceneFacts facts;
  for (const anim::Animation& animation : runtime.animations) {
    facts.animations.push_back({animation.name, static_cast<double>(animation.duration)});
  }
  facts.weightsBones = runtime.paletteBones;
  std::sort(facts.weightsBones.begin(), facts.weightsBones.end());
  facts.weightsBones.erase(std::unique(facts.weightsBones.begin(), facts.weightsBones.end()),
                           facts.weightsBones.end());
  facts.boneNames = runtime.skeleton.names;
  facts.gpuSkinningAvailable = gpuSkinningAvailable;
  return facts;
}

ViewerState initialViewerState(const SceneFacts& facts, bool playing) {
  ViewerState state;
  if (!facts.animations.empty()) state.animation = 0;
  state.playing = playing;
  return state;
}

double playbackSpeed(const ViewerState& state) { return std::ldexp(1.0, state.speedExponent); }

std::optional<size_t> animationFor(const ViewerState& state) {
  return state.bindPose ? std::nullopt : state.animation;
}

double durationOf(const ViewerState& state, const SceneFacts& facts) {
  if (!state.animation || *state.animation >= facts.animations.size()) return 0.0;
  return facts.animations[*state.animation].durationSeconds;
}

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::vector<std::string> helpLines() {
  auto label = [](const KeyBinding& b) {
    return b.modifier.empty() ? std::string(b.keys) : std::string(b.modifier) + "+" + std::string(b.keys);
  };
  size_t width = 0;
  for (const KeyBinding& binding : kBindings) width = std::max(width, label(binding).size());
  std::vector<std::string> lines;
  for (const KeyBinding& binding : kBindings) {
    std::string line = label(binding);
    line.resize(width + 3, ' ');
    lines.push_back(line + std::string(binding.description));
  }
  return lines;
}

bool applyKey(ViewerState& state, Key key, Modifiers modifiers, const SceneFacts& facts) {
  const KeyBinding* binding = findBinding(key, modifiers.shift);
  if (!binding && modifiers.shift) binding = findBinding(key, false);
  if (!binding) return false;
  applyAction(state, binding->action, facts);
  return true;
}

void applyAction(ViewerState& state, Action action, const SceneFacts& facts) {
  switch (action) {
    case Action::TogglePlay: state.playing = !state.playing; break;
    case Action::StepBack: stepFrame(state, -1, facts); break;
    case Action::StepForward: stepFrame(state, +1, facts); break;
    case Action::SpeedUp: state.speedExponent = std::min(state.speedExponent + 1, kMaxSpeedExponent); break;
    case Action::SpeedDown: state.speedExponent = std::max(state.speedExponent - 1, kMinSpeedExponent); break;
    case Action::PreviousAnimation: changeAnimation(state, -1, facts); break;
    case Action::NextAnimation: changeAnimation(state, +1, facts); break;
    case Action::Rewind: state.seconds = 0.0; break;
    case Action::FrontView: usePreset(state, "front"); break;
    case Action::SideView: usePreset(state, "side"); break;
    case Action::TopView: usePreset(state, "top"); break;
    case Action::ThreeQuarterView: usePreset(state, "three-quarter"); break;
    case Action::ResetCamera: state.camera = CameraState{}; break;
    case Action::ZoomIn: zoomBySteps(state, 1.0f); break;
    case Action::ZoomOut: zoomBySteps(state, -1.0f); break;
    case Action::ToggleSkeleton: state.skeleton = !state.skeleton; break;
    case Action::ToggleWireframe: state.wireframe = !state.wireframe; break;
    case Action::ToggleGrid: state.grid = !state.grid; break;
    case Action::ToggleBindPose: state.bindPose = !state.bindPose; break;
    case Action::NextWeightsBone: cycleWeightsBone(state, +1, facts); break;
    case Action::PreviousWeightsBone: cycleWeightsBone(state, -1, facts); break;
    case Action::ToggleSkinning: state.gpuSkinning = facts.gpuSkinningAvailable && !state.gpuSkinning; break;
    case Action::Screenshot: state.screenshotRequested = true; break;
    case Action::ToggleRecording: state.recordingToggleRequested = true; break;
    case Action::ToggleHelp: state.helpVisible = !state.helpVisible; break;
    case Action::TogglePanel: state.panelVisible = !state.panelVisible; break;
    case Action::Quit: state.quitRequested = true; break;
  }
}

void applyDrag(ViewerState& state, MouseButton button, Modifiers modifiers, glm::vec2 deltaPixels,
               const ViewGeometry& geometry) {
  const glm::vec2 size = geometry.windowSize;
  if (!(size.x > 0.0f && size.y > 0.0f)) return;  // minimised
  CameraState& camera = state.camera;
  const bool pan = button == MouseButton::Middle || (button == MouseButton::Left && modifiers.shift);
  if (pan) {
    // At the target's depth (distance d) a pixel spans 2 d tan(fov / 2) /
    // height scene units; moving the target against the drag keeps the point
    // under the cursor under it.
    const view::OrbitCamera current =
        cameraFor(state, geometry.framingBounds, size.x / size.y, geometry.fovYDegrees);
    const float radius = std::max(geometry.framingBounds.radius(), 1e-4f);
    const float unitsPerPixel = 2.0f * current.distance * std::tan(glm::radians(geometry.fovYDegrees) * 0.5f) / size.y;
    camera.pan.x -= deltaPixels.x * unitsPerPixel / radius;
    camera.pan.y += deltaPixels.y * unitsPerPixel / radius;
  } else if (button == MouseButton::Left) {
    camera.azimuthDegrees = std::remainder(camera.azimuthDegrees - 360.0f * deltaPixels.x / size.x, 360.0f);
    camera.elevationDegrees =
        std::clamp(camera.elevationDegrees + 180.0f * deltaPixels.y / size.y, -kMaxOrbitElevation, kMaxOrbitElevation);
  } else if (button == MouseButton::Right) {
    camera.distanceFactor *= std::pow(4.0f, deltaPixels.y / size.y);
    clampDistanceFactor(camera);
  }
}

void applyScroll(ViewerState& state, float wheelSteps) {
  if (std::isfinite(wheelSteps)) zoomBySteps(state, wheelSteps);
}

void applyDrop(ViewerState& state, std::span<const std::filesystem::path> paths) {
  if (!paths.empty()) state.reloadModel = paths.front();
}

void advanceTime(ViewerState& state, double dtSeconds, const SceneFacts& facts) {
  if (!state.playing || !(dtSeconds > 0.0) || !std::isfinite(dtSeconds)) return;
  const double duration = durationOf(state, facts);
  if (!(duration > 0.0)) {
    state.seconds = 0.0;
    return;
  }
  state.seconds = anim::playbackTime(state.seconds + dtSeconds * playbackSpeed(state), duration, anim::PlaybackMode::Loop);
}

void scrubTo(ViewerState& state, double seconds, const SceneFacts& facts) {
  if (std::isnan(seconds)) return;
  state.seconds = std::clamp(seconds, 0.0, durationOf(state, facts));
}

void selectAnimation(ViewerState& state, size_t animation, const SceneFacts& facts) {
  if (animation >= facts.animations.size()) return;
  state.animation = animation;
  state.seconds = 0.0;
  state.bindPose = false;  // choosing an animation is asking to see it
}

view::OrbitCamera cameraFor(const ViewerState& state, const scene::Bounds& framingBounds, float aspect,
                              float fovYDegrees) {
  const CameraState& view = state.camera;
  view::OrbitCamera camera =
      view::frameBounds(framingBounds, aspect, view.azimuthDegrees, view.elevationDegrees, fovYDegrees);
  // Only touched when the state differs from the framing, so that the
  // untouched state is frameBounds' camera to the bit.
  if (view.distanceFactor != 1.0f) {
    const float framed = camera.distance;
    camera.distance = framed * view.distanceFactor;
    // Every depth changes by the same amount as the distance.
    const float shift = camera.distance - framed;
    camera.nearPlane = std::max(camera.nearPlane + shift, camera.distance * 0.001f);
    camera.farPlane = std::max(camera.farPlane + shift, camera.nearPlane * 2.0f);
  }
  if (view.pan != glm::vec2(0.0f)) {
    // Rows of the view rotation are the camera's right and up in the world.
    // Moving eye and target together across the view changes no depth.
    const glm::mat4 rotation = camera.view();
    const glm::vec3 right(rotation[0][0], rotation[1][0], rotation[2][0]);
    const glm::vec3 up(rotation[0][1], rotation[1][1], rotation[2][1]);
    const float radius = std::max(framingBounds.radius(), 1e-4f);
    camera.target += radius * (view.pan.x * right + view.pan.y * up);
  }
  return camera;
}

render::SceneLook lookFor(const ViewerState& state, glm::vec4 background) {
  render::SceneLook look;
  look.background = background;
  look.skeleton = state.skeleton;
  look.wireframe = state.wireframe;
  look.grid = state.grid;
  look.weightsBone = state.weightsBone;
  return look;
}

render::SkinningPath skinningFor(const ViewerState& state) {
  return state.gpuSkinning ? render::SkinningPath::Gpu : render::SkinningPath::Cpu;
}

bool rendererSettingsDiffer(const ViewerState& before, const ViewerState& after) {
  return before.skeleton != after.skeleton || before.wireframe != after.wireframe || before.grid != after.grid ||
         before.weightsBone != after.weightsBone || before.gpuSkinning != after.gpuSkinning;
}

void DragTracker::press(MouseButton button, glm::vec2 position, Modifiers modifiers) {
  if (button_) return;  // a second button during a drag is ignored
  button_ = button;
  modifiers_ = modifiers;
  last_ = position;
}

std::optional<DragTracker::Drag> DragTracker::move(glm::vec2 position) {
  if (!button_) return std::nullopt;
  const glm::vec2 delta = position - last_;
  last_ = position;
  if (delta == glm::vec2(0.0f)) return std::nullopt;
  return Drag{*button_, modifiers_, delta};
}

std::optional<DragTracker::Drag> DragTracker::release(MouseButton button, glm::vec2 position) {
  if (!button_ || *button_ != button) return std::nullopt;
  std::optional<Drag> last = move(position);
  button_.reset();
  return last;
}

}  // namespace skinview::viewer
