// --script files: every event, comments, paths, limits, and every error
// message with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/viewer/input_script.hpp"

using namespace skinview;
using namespace skinview::viewer;

namespace {

const std::filesystem::path kBase = "/scripts/demo";

InputScript parsed(std::string_view text) {
  Result<InputScript> script = parseInputScriptText(text, kBase, "s.txt");
  EXPECT_TRUE(script.ok()) << script.error();
  return script.ok() ? std::move(script).value() : InputScript{};
}

std::string errorOf(std::string_view text) {
  Result<InputScript> script = parseInputScriptText(text, kBase, "s.txt");
  EXPECT_FALSE(script.ok()) << text;
  return script.ok() ? std::string() : script.error();
}

template <typename Event>
const Event& only(const InputScript& script) {
  EXPECT_EQ(script.events.size(), 1u);
  static const Event none{};
  if (script.events.empty() || !std::holds_alternative<Event>(script.events[0].action)) return none;
  return std::get<Event>(script.events[0].action);
}

std::filesystem::path outputFolder() {
  const std::filesystem::path folder = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "input_script";
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace

TEST(InputScript, ParsesEveryEvent) {
  const InputScript script = parsed(
      "# a demo\n"
      "\n"
      "0 key space\n"
      "0 key H shift ctrl alt  # previous bone\n"
      "0.5 mouse-down left 640 360 shift\n"
      "0.6 mouse-move 700.5 350\n"
      "0.7 mouse-up left 700 -10\n"
      "1 scroll -2.5\n"
      "1 drop ../models/my man.glb\n"
      "1 resize 800 600\n"
      "2 screenshot out/shot#1.png\n"
      "2.5 wait\n"
      "3 quit\n");
  ASSERT_EQ(script.events.size(), 11u);
  EXPECT_TRUE(script.endsWithQuit);
  EXPECT_EQ(script.endSeconds(), 3.0);
  const auto& key = std::get<KeyEvent>(script.events[0].action);
  EXPECT_EQ(key.key, Key::Space);
  EXPECT_EQ(key.modifiers, Modifiers{});
  EXPECT_EQ(script.events[0].line, 3u);
  const auto& shifted = std::get<KeyEvent>(script.events[1].action);
  EXPECT_EQ(shifted.key, Key::H);
  EXPECT_EQ(shifted.modifiers, (Modifiers{true, true, true}));
  const auto& down = std::get<MouseDownEvent>(script.events[2].action);
  EXPECT_EQ(down.button, MouseButton::Left);
  EXPECT_EQ(down.position, glm::vec2(640.0f, 360.0f));
  EXPECT_TRUE(down.modifiers.shift);
  EXPECT_EQ(script.events[2].seconds, 0.5);
  EXPECT_EQ(std::get<MouseMoveEvent>(script.events[3].action).position, glm::vec2(700.5f, 350.0f));
  const auto& up = std::get<MouseUpEvent>(script.events[4].action);
  EXPECT_EQ(up.button, MouseButton::Left);
  EXPECT_EQ(up.position, glm::vec2(700.0f, -10.0f));
  EXPECT_EQ(std::get<ScrollEvent>(script.events[5].action).steps, -2.5f);
  EXPECT_EQ(std::get<DropEvent>(script.events[6].action).path, std::filesystem::path("/scripts/models/my man.glb"));
  const auto& resize = std::get<ResizeEvent>(script.events[7].action);
  EXPECT_EQ(resize.width, 800u);
  EXPECT_EQ(resize.height, 600u);
  EXPECT_EQ(std::get<ScreenshotEvent>(script.events[8].action).path,
            std::filesystem::path("/scripts/demo/out/shot#1.png"));
  EXPECT_TRUE(std::holds_alternative<WaitEvent>(script.events[9].action));
  EXPECT_TRUE(std::holds_alternative<QuitEvent>(script.events[10].action));
  EXPECT_EQ(script.events[10].line, 13u);
  EXPECT_EQ(eventName(script.events[2].action), "mouse-down");
  EXPECT_EQ(eventName(script.events[10].action), "quit");
}

TEST(InputScript, AcceptsCrlfTabsAbsolutePathsAndNoQuit) {
  const InputScript script = parsed("\t0\tkey\tf12\r\n1 drop /abs/m.gltf\r\n  # indented comment\r\n");
  ASSERT_EQ(script.events.size(), 2u);
  EXPECT_EQ(std::get<KeyEvent>(script.events[0].action).key, Key::F12);
  EXPECT_EQ(std::get<DropEvent>(script.events[1].action).path, std::filesystem::path("/abs/m.gltf"));
  EXPECT_FALSE(script.endsWithQuit);
  EXPECT_TRUE(parsed("").events.empty());
  EXPECT_EQ(parsed("").endSeconds(), 0.0);
  EXPECT_EQ(only<KeyEvent>(parsed("0 key 7")).key, Key::Digit7);
  EXPECT_EQ(only<MouseDownEvent>(parsed("0 mouse-down right 1 2")).button, MouseButton::Right);
  EXPECT_EQ(only<MouseUpEvent>(parsed("0 mouse-up middle 1 2")).button, MouseButton::Middle);
}

TEST(InputScript, ErrorsNameTheLineAndTheToken) {
  EXPECT_EQ(errorOf("0 key space\n\n# c\n1 klick left"),
            "s.txt:4: unknown event 'klick' (events: key, mouse-down, mouse-move, mouse-up, scroll, drop, resize, "
            "screenshot, wait, quit)");
  EXPECT_EQ(errorOf("0 wait\n2 wait\n1.5 quit"),
            "s.txt:3: time 1.5 is before the previous event's 2 (times must not decrease)");
  EXPECT_EQ(errorOf("soon key space"),
            "s.txt:1: time 'soon' is not a number of seconds (a line is TIME EVENT ARGS...)");
  EXPECT_EQ(errorOf("inf key space"), "s.txt:1: time 'inf' is not a number of seconds (a line is TIME EVENT ARGS...)");
  EXPECT_EQ(errorOf("-1 key space"), "s.txt:1: time '-1' is negative");
  EXPECT_EQ(errorOf("\n0.5 # nothing"),
            "s.txt:2: missing the event after the time 0.5 (events: key, mouse-down, mouse-move, mouse-up, scroll, "
            "drop, resize, screenshot, wait, quit)");
  EXPECT_EQ(errorOf("0 key"), "s.txt:1: key: missing NAME (usage: key NAME [shift] [ctrl] [alt])");
  EXPECT_EQ(errorOf("0 key spcae"), "s.txt:1: key: unknown key 'spcae' (keys: " + keyNameList() + ")");
  EXPECT_NE(keyNameList().find("space, left, right"), std::string::npos);
  EXPECT_EQ(errorOf("0 key h shfit"), "s.txt:1: key: unknown modifier 'shfit' (modifiers: shift, ctrl, alt)");
  EXPECT_EQ(errorOf("0 mouse-down lft 1 2"),
            "s.txt:1: mouse-down: unknown button 'lft' (buttons: left, middle, right)");
  EXPECT_EQ(errorOf("0 mouse-down left 1"),
            "s.txt:1: mouse-down: missing Y (usage: mouse-down BUTTON X Y [shift] [ctrl] [alt])");
  EXPECT_EQ(errorOf("0 mouse-down left 1 2 hold"),
            "s.txt:1: mouse-down: unknown modifier 'hold' (modifiers: shift, ctrl, alt)");
  EXPECT_EQ(errorOf("0 mouse-move 1x 2"), "s.txt:1: mouse-move: X '1x' is not a number");
  EXPECT_EQ(errorOf("0 mouse-move 1 nan"), "s.txt:1: mouse-move: Y 'nan' is not a number");
  EXPECT_EQ(errorOf("0 mouse-move 1 2 3"), "s.txt:1: mouse-move: unexpected '3' (usage: mouse-move X Y)");
  EXPECT_EQ(errorOf("0 mouse-up left"), "s.txt:1: mouse-up: missing X (usage: mouse-up BUTTON X Y)");
  EXPECT_EQ(errorOf("0 mouse-up left 1 2 shift"), "s.txt:1: mouse-up: unexpected 'shift' (usage: mouse-up BUTTON X Y)");
  EXPECT_EQ(errorOf("0 scroll"), "s.txt:1: scroll: missing STEPS (usage: scroll STEPS)");
  EXPECT_EQ(errorOf("0 scroll up"), "s.txt:1: scroll: STEPS 'up' is not a number");
  EXPECT_EQ(errorOf("0 drop   # no path"), "s.txt:1: drop: missing PATH (usage: drop PATH)");
  EXPECT_EQ(errorOf("0 resize 0 600"), "s.txt:1: resize: W '0' must be a whole number of pixels from 1 to 16384");
  EXPECT_EQ(errorOf("0 resize 800 16385"),
            "s.txt:1: resize: H '16385' must be a whole number of pixels from 1 to 16384");
  EXPECT_EQ(errorOf("0 resize 800.5 600"),
            "s.txt:1: resize: W '800.5' must be a whole number of pixels from 1 to 16384");
  EXPECT_EQ(errorOf("0 resize 800"), "s.txt:1: resize: missing H (usage: resize W H)");
  EXPECT_EQ(errorOf("0 screenshot"), "s.txt:1: screenshot: missing PATH (usage: screenshot PATH.png)");
  EXPECT_EQ(errorOf("0 screenshot a.jpg"), "s.txt:1: screenshot: '/scripts/demo/a.jpg' must be a .png file");
  EXPECT_EQ(errorOf("0 wait 5"), "s.txt:1: wait: unexpected '5' (usage: wait)");
  EXPECT_EQ(errorOf("0 quit now"), "s.txt:1: quit: unexpected 'now' (usage: quit)");
  EXPECT_EQ(errorOf("0 quit\n1 key space"), "s.txt:2: key after the quit on line 1 would never run");
}

TEST(InputScript, LimitsTheEventCount) {
  std::string text;
  for (size_t i = 0; i < kMaxScriptEvents; ++i) text += "0 wait\n";
  EXPECT_EQ(parsed(text).events.size(), kMaxScriptEvents);
  text += "1 quit\n";
  EXPECT_EQ(errorOf(text), "s.txt:100001: more than 100000 events (the limit of a script)");
}

TEST(InputScript, ReadsFilesResolvingPathsAgainstTheirFolder) {
  const std::filesystem::path file = outputFolder() / "demo.txt";
  std::ofstream(file) << "0 screenshot shots/a.png\n0.1 klick\n";
  Result<InputScript> bad = parseInputScript(file);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().rfind(file.string() + ":2: unknown event 'klick'", 0), 0u) << bad.error();
  std::ofstream(file) << "0 screenshot shots/a.png\n";
  Result<InputScript> good = parseInputScript(file);
  ASSERT_TRUE(good.ok()) << good.error();
  EXPECT_EQ(good->name, file.string());
  EXPECT_EQ(std::get<ScreenshotEvent>(good->events[0].action).path, outputFolder() / "shots/a.png");

  EXPECT_EQ(parseInputScript(outputFolder() / "missing.txt").error(),
            (outputFolder() / "missing.txt").string() + ": no such script");
  EXPECT_EQ(parseInputScript(outputFolder()).error(), outputFolder().string() + ": is a folder, not a script");
}

TEST(InputScript, LimitsTheFileSize) {
  const std::filesystem::path file = outputFolder() / "big.txt";
  std::string text(kMaxScriptBytes, ' ');
  text.replace(0, 7, "0 quit\n");
  std::ofstream(file, std::ios::binary) << text;
  EXPECT_TRUE(parseInputScript(file).ok()) << "exactly 1 MiB";
  std::ofstream(file, std::ios::binary) << text << ' ';
  EXPECT_EQ(parseInputScript(file).error(),
            file.string() + ": the script is larger than the limit of 1 MiB (1048576 bytes)");
}

TEST(ScriptPlayer, HandsOutEventsAsTheFrameClockPassesThem) {
  const InputScript script = parsed("0 key b\n0 key w\n0.35 key g\n0.36 key p\n1 quit\n");
  ScriptPlayer player(script);
  EXPECT_EQ(player.takeDue(ScriptPlayer::clockAtFrame(0)).size(), 2u);
  for (uint64_t frame = 1; frame < 21; ++frame) EXPECT_TRUE(player.takeDue(ScriptPlayer::clockAtFrame(frame)).empty());
  // 0.35 s is frame 21 exactly; 0.36 s is after frame 21, so it waits for frame 22.
  std::span<const ScriptEvent> due = player.takeDue(ScriptPlayer::clockAtFrame(21));
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(std::get<KeyEvent>(due[0].action).key, Key::G);
  EXPECT_EQ(player.takeDue(ScriptPlayer::clockAtFrame(22)).size(), 1u);
  EXPECT_FALSE(player.finished());
  EXPECT_EQ(player.takeDue(ScriptPlayer::clockAtFrame(60)).size(), 1u);
  EXPECT_TRUE(player.finished());
  EXPECT_TRUE(player.takeDue(100.0).empty());
  EXPECT_EQ(ScriptPlayer::clockAtFrame(21), 0.35);
}
