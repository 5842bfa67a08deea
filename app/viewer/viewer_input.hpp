#pragma once
// GLFW's events as the viewer's inputs (the same actions an input script
// holds), so that the window and a script drive the controls identically.
#include <optional>

#include "app/viewer/glfw_window.hpp"
#include "app/viewer/input_script.hpp"

namespace skinview::viewer {

// A key press or repeat (releases are dropped), a mouse button, a cursor
// move, a wheel turn or the first file of a drop; nothing for events the
// viewer does not use (resizes are handled by the window loop itself) or keys
// it has no binding for.
std::optional<ScriptAction> mapWindowEvent(const WindowEvent& event);

// GLFW_KEY_* to Key (US layout; '=' and keypad + are Plus).
std::optional<Key> keyFromGlfw(int glfwKey);
Modifiers modifiersFromGlfw(int glfwMods);

}  // namespace skinview::viewer
