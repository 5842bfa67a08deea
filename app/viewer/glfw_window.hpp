#pragma once
// The GLFW side of the viewer: the library's lifetime, one window with a
// Vulkan surface, and the window's events queued as plain data, so that the
// frame loop handles a scripted event and a real one the same way.
#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/handles.hpp"
#include "engine/gpu/instance.hpp"
#include "engine/util/result.hpp"

struct GLFWwindow;

namespace skinview::viewer {

// One event from the window system, in window coordinates (pixels from the
// top left). GLFW's key and modifier codes are kept as they are; the viewer
// maps them (viewer_input.cpp).
struct WindowEvent {
  enum class Kind { Key, MouseButton, CursorMove, Scroll, Drop, Resize };
  Kind kind = Kind::Key;
  int key = 0;       // GLFW_KEY_* (Key) or GLFW_MOUSE_BUTTON_* (MouseButton)
  int action = 0;    // GLFW_PRESS, GLFW_RELEASE, GLFW_REPEAT
  int mods = 0;      // GLFW_MOD_* bits
  glm::vec2 position{0.0f};  // CursorMove; Scroll: (x, y) offsets
  std::vector<std::string> paths;  // Drop
};

// glfwInit and glfwTerminate. Fails with a readable reason when there is no
// display (DISPLAY unset or the X server unreachable), naming the variable
// and suggesting `skinview render`.
class GlfwLibrary {
 public:
  static Result<std::unique_ptr<GlfwLibrary>> init();
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;

  // The instance extensions a window surface needs (VK_KHR_surface and the
  // platform's), or an error when GLFW finds no Vulkan loader.
  static Result<std::vector<std::string>> requiredInstanceExtensions();

 private:
  GlfwLibrary() = default;
};

class GlfwWindow {
 public:
  // A resizable window of `width` x `height` screen pixels without a GL
  // context. Requires a live GlfwLibrary.
  static Result<std::unique_ptr<GlfwWindow>> create(const std::string& title, int width, int height);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // The surface for `instance`; the caller keeps it alive no longer than
  // the instance (gpu::Surface destroys it).
  Result<gpu::Surface> createSurface(const gpu::Instance& instance) const;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void setTitle(const std::string& title);
  void setSize(int width, int height);
  // In pixels of the framebuffer (the swapchain's size); 0 x 0 when minimised.
  VkExtent2D framebufferSize() const;
  glm::vec2 windowSize() const;

  // Processes the window system's messages: the callbacks append to the queue.
  void pollEvents();
  // Events since the last call, in order.
  std::vector<WindowEvent> takeEvents();

 private:
  GlfwWindow() = default;
  GLFWwindow* window_ = nullptr;
  std::vector<WindowEvent> events_;
};

}  // namespace skinview::viewer
