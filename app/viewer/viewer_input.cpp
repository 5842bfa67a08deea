#include "app/viewer/viewer_input.hpp"

#include <GLFW/glfw3.h>

namespace skinview::viewer {

std::optional<Key> keyFromGlfw(int k) {
  if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z) return letterKey(static_cast<char>('a' + (k - GLFW_KEY_A)));
  if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) return digitKey(k - GLFW_KEY_0);
  if (k >= GLFW_KEY_KP_0 && k <= GLFW_KEY_KP_9) return digitKey(k - GLFW_KEY_KP_0);
  if (k >= GLFW_KEY_F1 && k <= GLFW_KEY_F12) return static_cast<Key>(static_cast<int>(Key::F1) + (k - GLFW_KEY_F1));
  switch (k) {
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_END: return Key::End;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: return Key::Enter;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: return Key::Plus;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
    default: return std::nullopt;
  }
}

Modifiers modifiersFromGlfw(int mods) {
  return {(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_ALT) != 0};
}

namespace {

std::optional<MouseButton> buttonFromGlfw(int button) {
  switch (button) {
    case GLFW_MOUSE_BUTTON_LEFT: return MouseButton::Left;
    case GLFW_MOUSE_BUTTON_MIDDLE: return MouseButton::Middle;
    case GLFW_MOUSE_BUTTON_RIGHT: return MouseButton::Right;
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<ScriptAction> mapWindowEvent(const WindowEvent& e) {
  switch (e.kind) {
    case WindowEvent::Kind::Key: {
      if (e.action == GLFW_RELEASE) return std::nullopt;
      const std::optional<Key> key = keyFromGlfw(e.key);
      if (!key) return std::nullopt;
      return KeyEvent{*key, modifiersFromGlfw(e.mods)};
    }
    case WindowEvent::Kind::MouseButton: {
      const std::optional<MouseButton> button = buttonFromGlfw(e.key);
      if (!button) return std::nullopt;
      if (e.action == GLFW_PRESS) return MouseDownEvent{*button, e.position, modifiersFromGlfw(e.mods)};
      return MouseUpEvent{*button, e.position};
    }
    case WindowEvent::Kind::CursorMove:
      return MouseMoveEvent{e.position};
    case WindowEvent::Kind::Scroll:
      return ScrollEvent{e.position.y};
    case WindowEvent::Kind::Drop:
      if (e.paths.empty()) return std::nullopt;
      return DropEvent{e.paths.front()};
    case WindowEvent::Kind::Resize:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace skinview::viewer
