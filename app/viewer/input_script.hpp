#pragma once
// `skinview view --script FILE`: timed input events replayed against a
// simulated clock, for tests and demos that must be the same on every run.
//
// The format, one event per line; blank lines and comments (from a `#` that
// starts a word to the end of the line) are ignored:
//
//   TIME EVENT ARGS...
//   0     key space                  # NAME [shift] [ctrl] [alt]; names as keyFromName
//   0.5   mouse-down left 640 360    # BUTTON X Y [shift] [ctrl] [alt]: the drag's modifiers
//   0.6   mouse-move 700 360         # X Y in window pixels from the top left
//   0.7   mouse-up left 700 360      # BUTTON X Y
//   1     scroll 2                   # STEPS, positive toward the model
//   1     drop ../models/man.glb     # PATH: the rest of the line, relative to the script's folder
//   1     resize 800 600             # W H, window pixels, 1 to 16384
//   2     screenshot out/shot.png    # PATH (.png), relative to the script's folder
//   3     wait                       # nothing: keeps the window open until then
//   3     quit
//
// TIME is seconds of the simulated clock, a decimal number >= 0, never less
// than the line before. In script mode the window advances exactly
// kScriptFrameSeconds per frame, whatever the wall clock: frame n is at
// n * kScriptFrameSeconds. Before drawing frame n it advances the animation
// one frame (n >= 1), then applies every event due (TIME <= the clock), in
// file order, so that a screenshot at TIME shows the state at TIME. A script
// without `quit` quits after the frame of its last event; nothing may follow
// a `quit`.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "app/viewer/viewer_controls.hpp"
#include "engine/util/result.hpp"

namespace skinview::viewer {

inline constexpr double kScriptFramesPerSecond = 60.0;
inline constexpr double kScriptFrameSeconds = 1.0 / kScriptFramesPerSecond;
inline constexpr size_t kMaxScriptBytes = 1024 * 1024;
inline constexpr size_t kMaxScriptEvents = 100000;
inline constexpr uint32_t kMaxScriptWindowSize = 16384;

struct KeyEvent {
  Key key;
  Modifiers modifiers;
};
struct MouseDownEvent {
  MouseButton button;
  glm::vec2 position;  // window pixels, y down
  Modifiers modifiers;
};
struct MouseMoveEvent {
  glm::vec2 position;
};
struct MouseUpEvent {
  MouseButton button;
  glm::vec2 position;
};
struct ScrollEvent {
  float steps;  // wheel steps, positive toward the model (applyScroll)
};
struct DropEvent {
  std::filesystem::path path;  // resolved against the script's folder
};
struct ResizeEvent {
  uint32_t width;
  uint32_t height;
};
struct ScreenshotEvent {
  std::filesystem::path path;  // a .png, resolved against the script's folder
};
struct WaitEvent {};
struct QuitEvent {};

using ScriptAction = std::variant<KeyEvent, MouseDownEvent, MouseMoveEvent, MouseUpEvent, ScrollEvent, DropEvent,
                                  ResizeEvent, ScreenshotEvent, WaitEvent, QuitEvent>;

struct ScriptEvent {
  double seconds = 0.0;  // of the simulated clock
  size_t line = 0;       // 1-based, for messages
  ScriptAction action;
};

struct InputScript {
  std::string name;                  // as messages name the script
  std::vector<ScriptEvent> events;   // in file order, times non-decreasing
  bool endsWithQuit = false;         // otherwise the window quits after the last event
  // The clock of the last event (0 for an empty script).
  double endSeconds() const { return events.empty() ? 0.0 : events.back().seconds; }
};

// Reads and parses a script of at most kMaxScriptBytes. Relative paths in
// drop and screenshot are resolved against the script's folder. Errors name
// the file and line: "script.txt:4: unknown event 'klick' (events: key, ...)".
Result<InputScript> parseInputScript(const std::filesystem::path& file);
// The same for text in memory; `name` stands for the file in messages.
Result<InputScript> parseInputScriptText(std::string_view text, const std::filesystem::path& baseFolder,
                                         std::string_view name);

// The name of an event kind as scripts spell it ("mouse-down").
std::string_view eventName(const ScriptAction& action);

// Hands out a script's events as the simulated clock passes them.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(const InputScript& script) : events_(script.events) {}

  // The clock at frame n: n / kScriptFramesPerSecond computed afresh (no
  // accumulated rounding), so that a TIME on the frame grid, such as 0.35,
  // parses to exactly the clock of its frame.
  static double clockAtFrame(uint64_t frame) { return static_cast<double>(frame) / kScriptFramesPerSecond; }
  // The events due by `clockSeconds` (TIME <= clock, with 1e-9 s of
  // tolerance) not handed out before, in file order.
  std::span<const ScriptEvent> takeDue(double clockSeconds);
  bool finished() const { return next_ == events_.size(); }

 private:
  std::span<const ScriptEvent> events_;
  size_t next_ = 0;
};

}  // namespace skinview::viewer
