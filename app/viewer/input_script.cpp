#include "app/viewer/input_script.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <utility>
#include <optional>
#include <system_error>
#include <type_traits>

namespace skinview::viewer {
namespace {

constexpr std::string_view kEventList =
    "key, mouse-down, mouse-move, mouse-up, scroll, drop, resize, screenshot, wait, quit";

struct Usage {
  std::string_view event;
  std::string_view usage;
};
constexpr Usage kUsages[] = {
    {"key", "key NAME [shift] [ctrl] [alt]"},
    {"mouse-down", "mouse-down BUTTON X Y [shift] [ctrl] [alt]"},
    {"mouse-move", "mouse-move X Y"},
    {"mouse-up", "mouse-up BUTTON X Y"},
    {"scroll", "scroll STEPS"},
    {"drop", "drop PATH"},
    {"resize", "resize W H"},
    {"screenshot", "screenshot PATH.png"},
    {"wait", "wait"},
    {"quit", "quit"},
};
// eventName() indexes this table by the variant's alternative.
static_assert(std::size(kUsages) == std::variant_size_v<ScriptAction>);

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && isBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && isBlank(text.back())) text.remove_suffix(1);
  return text;
}

// The line without its comment: from a '#' at the start of a word.
std::string_view withoutComment(std::string_view line) {
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '#' && (i == 0 || isBlank(line[i - 1]))) return line.substr(0, i);
  }
  return line;
}

// Splits off the first word of `rest`.
std::string_view nextWord(std::string_view& rest) {
  rest = trim(rest);
  size_t end = 0;
  while (end < rest.size() && !isBlank(rest[end])) ++end;
  const std::string_view word = rest.substr(0, end);
  rest.remove_prefix(end);
  return word;
}

template <typename Number>
std::optional<Number> parseNumber(std::string_view token) {
  Number value{};
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  if constexpr (std::is_floating_point_v<Number>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

// One line's event after its time: the words that follow, and messages
// prefixed "NAME:LINE: EVENT: ".
class LineParser {
 public:
  LineParser(std::string prefix, std::string_view event, std::string_view rest)
      : prefix_(std::move(prefix)), event_(event), rest_(rest) {
    for (const Usage& u : kUsages) {
      if (u.event == event) usage_ = u.usage;
    }
  }

  Error error(const std::string& what) const { return makeError(prefix_ + std::string(event_) + ": " + what); }

  Result<std::string_view> word(std::string_view argument) {
    const std::string_view w = nextWord(rest_);
    if (w.empty()) return error("missing " + std::string(argument) + " (usage: " + std::string(usage_) + ")");
    return w;
  }
  Result<float> number(std::string_view argument) {
    Result<std::string_view> w = word(argument);
    if (!w) return w.failure();
    const std::optional<float> value = parseNumber<float>(*w);
    if (!value) return error(std::string(argument) + " '" + std::string(*w) + "' is not a number");
    return *value;
  }
  Result<uint32_t> pixels(std::string_view argument) {
    Result<std::string_view> w = word(argument);
    if (!w) return w.failure();
    const std::optional<uint32_t> value = parseNumber<uint32_t>(*w);
    if (!value || *value < 1 || *value > kMaxScriptWindowSize) {
      return error(std::string(argument) + " '" + std::string(*w) + "' must be a whole number of pixels from 1 to " +
                   std::to_string(kMaxScriptWindowSize));
    }
    return *value;
  }
  Result<glm::vec2> position() {
    Result<float> x = number("X");
    if (!x) return x.failure();
    Result<float> y = number("Y");
    if (!y) return y.failure();
    return glm::vec2(*x, *y);
  }
  Result<MouseButton> button() {
    Result<std::string_view> w = word("BUTTON");
    if (!w) return w.failure();
    const std::optional<MouseButton> b = mouseButtonFromName(*w);
    if (!b) return error("unknown button '" + std::string(*w) + "' (buttons: left, middle, right)");
    return *b;
  }
  // Any of shift, ctrl, alt, to the end of the line.
  Result<Modifiers> modifiers() {
    Modifiers m;
    for (std::string_view w = nextWord(rest_); !w.empty(); w = nextWord(rest_)) {
      if (w == "shift") m.shift = true;
      else if (w == "ctrl") m.control = true;
      else if (w == "alt") m.alt = true;
      else return error("unknown modifier '" + std::string(w) + "' (modifiers: shift, ctrl, alt)");
    }
    return m;
  }
  // The rest of the line, spaces and all, resolved against `base`.
  Result<std::filesystem::path> path(const std::filesystem::path& base) {
    const std::string_view text = trim(rest_);
    rest_ = {};
    if (text.empty()) return error("missing PATH (usage: " + std::string(usage_) + ")");
    const std::filesystem::path p(text);
    return p.is_absolute() ? p : (base / p).lexically_normal();
  }
  Result<void> end() {
    const std::string_view w = nextWord(rest_);
    if (!w.empty()) return error("unexpected '" + std::string(w) + "' (usage: " + std::string(usage_) + ")");
    return {};
  }

 private:
  std::string prefix_;
  std::string_view event_;
  std::string_view usage_;
  std::string_view rest_;
};

template <typename T>
Result<ScriptAction> finish(LineParser& parser, T action) {
  if (Result<void> ended = parser.end(); !ended) return ended.failure();
  return ScriptAction(std::move(action));
}

Result<ScriptAction> parseAction(LineParser& p, std::string_view event, const std::filesystem::path& base) {
  if (event == "key") {
    Result<std::string_view> name = p.word("NAME");
    if (!name) return name.failure();
    const std::optional<Key> key = keyFromName(*name);
    if (!key) return p.error("unknown key '" + std::string(*name) + "' (keys: " + keyNameList() + ")");
    Result<Modifiers> modifiers = p.modifiers();
    if (!modifiers) return modifiers.failure();
    return ScriptAction(KeyEvent{*key, *modifiers});
  }
  if (event == "mouse-down" || event == "mouse-up") {
    Result<MouseButton> button = p.button();
    if (!button) return button.failure();
    Result<glm::vec2> position = p.position();
    if (!position) return position.failure();
    if (event == "mouse-up") return finish(p, MouseUpEvent{*button, *position});
    Result<Modifiers> modifiers = p.modifiers();
    if (!modifiers) return modifiers.failure();
    return ScriptAction(MouseDownEvent{*button, *position, *modifiers});
  }
  if (event == "mouse-move") {
    Result<glm::vec2> position = p.position();
    if (!position) return position.failure();
    return finish(p, MouseMoveEvent{*position});
  }
  if (event == "scroll") {
    Result<float> steps = p.number("STEPS");
    if (!steps) return steps.failure();
    return finish(p, ScrollEvent{*steps});
  }
  if (event == "resize") {
    Result<uint32_t> width = p.pixels("W");
    if (!width) return width.failure();
    Result<uint32_t> height = p.pixels("H");
    if (!height) return height.failure();
    return finish(p, ResizeEvent{*width, *height});
  }
  if (event == "drop" || event == "screenshot") {
    Result<std::filesystem::path> path = p.path(base);
    if (!path) return path.failure();
    if (event == "drop") return ScriptAction(DropEvent{*path});
    if (path->extension() != ".png") return p.error("'" + path->string() + "' must be a .png file");
    return ScriptAction(ScreenshotEvent{*path});
  }
  if (event == "wait") return finish(p, WaitEvent{});
  return finish(p, QuitEvent{});
}

bool isKnownEvent(std::string_view event) {
  for (const Usage& u : kUsages) {
    if (u.event == event) return true;
  }
  return false;
}

}  // namespace

std::string_view eventName(const ScriptAction& action) { return kUsages[action.index()].event; }

Result<InputScript> parseInputScriptText(std::string_view text, const std::filesystem::path& baseFolder,
                                         std::string_view name) {
  InputScript script;
  script.name = std::string(name);
  std::string_view previousTime;
  size_t quitLine = 0;
  size_t lineNumber = 0;
  while (!text.empty()) {
    const size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++lineNumber;
    std::string_view rest = trim(withoutComment(line));
    if (rest.empty()) continue;

    const std::string prefix = script.name + ":" + std::to_string(lineNumber) + ": ";
    const std::string_view timeToken = nextWord(rest);
    const std::optional<double> seconds = parseNumber<double>(timeToken);
    if (!seconds) {
      return makeError(prefix + "time '" + std::string(timeToken) +
                       "' is not a number of seconds (a line is TIME EVENT ARGS...)");
    }
    if (*seconds < 0.0) return makeError(prefix + "time '" + std::string(timeToken) + "' is negative");
    if (!script.events.empty() && *seconds < script.events.back().seconds) {
      return makeError(prefix + "time " + std::string(timeToken) + " is before the previous event's " +
                       std::string(previousTime) + " (times must not decrease)");
    }
    const std::string_view event = nextWord(rest);
    if (event.empty()) {
      return makeError(prefix + "missing the event after the time " + std::string(timeToken) + " (events: " +
                       std::string(kEventList) + ")");
    }
    if (!isKnownEvent(event)) {
      return makeError(prefix + "unknown event '" + std::string(event) + "' (events: " + std::string(kEventList) + ")");
    }
    if (quitLine != 0) {
      return makeError(prefix + std::string(event) + " after the quit on line " + std::to_string(quitLine) +
                       " would never run");
    }
    if (script.events.size() == kMaxScriptEvents) {
      return makeError(prefix + "more than " + std::to_string(kMaxScriptEvents) + " events (the limit of a script)");
    }
    LineParser parser(prefix, event, rest);
    Result<ScriptAction> action = parseAction(parser, event, baseFolder);
    if (!action) return action.failure();
    if (std::holds_alternative<QuitEvent>(*action)) quitLine = lineNumber;
    script.events.push_back(ScriptEvent{*seconds, lineNumber, std::move(*action)});
    previousTime = timeToken;
  }
  script.endsWithQuit = quitLine != 0;
  return script;
}

Result<InputScript> parseInputScript(const std::filesystem::path& file) {
  const std::string label = file.string();
  std::error_code status;
  if (!std::filesystem::exists(file, status)) return makeError(label + ": no such script");
  if (std::filesystem::is_directory(file, status)) return makeError(label + ": is a folder, not a script");
  std::ifstream in(file, std::ios::binary);
  if (!in) return makeError(label + ": cannot open the script");
  // Reads one byte past the limit to tell "at the limit" from "over it".
  std::string text(kMaxScriptBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return makeError(label + ": cannot read the script");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxScriptBytes) {
    return makeError(label + ": the script is larger than the limit of 1 MiB (" + std::to_string(kMaxScriptBytes) +
                     " bytes)");
  }
  return parseInputScriptText(text, file.parent_path(), label);
}

std::span<const ScriptEvent> ScriptPlayer::takeDue(double clockSeconds) {
  const size_t first = next_;
  while (next_ < events_.size() && events_[next_].seconds <= clockSeconds + 1e-9) ++next_;
  return events_.subspan(first, next_ - first);
}

}  // namespace skinview::viewer
