#include "app/viewer/glfw_window.hpp"

#include <cstdlib>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace skinview::viewer {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no detail from GLFW";
  return description ? description : "GLFW error " + std::to_string(code);
}

GlfwWindow* owner(GLFWwindow* window) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window)); }

}  // namespace

Result<std::unique_ptr<GlfwLibrary>> GlfwLibrary::init() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    return makeError(
        "no display: DISPLAY is not set, so there is no X server to open a window on (start one, e.g. Xvfb, or "
        "render headlessly with `skinview render`)");
  }
  if (glfwInit() != GLFW_TRUE) {
    return makeError("cannot open the display '" + std::string(display ? display : wayland) + "': " + lastGlfwError() +
                     " (is the X server running? `skinview render` needs no display)");
  }
  if (glfwVulkanSupported() != GLFW_TRUE) {
    glfwTerminate();
    return makeError("GLFW found no Vulkan loader for a window surface: install libvulkan1 and mesa-vulkan-drivers");
  }
  return std::unique_ptr<GlfwLibrary>(new GlfwLibrary());
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

Result<std::vector<std::string>> GlfwLibrary::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr) return makeError("no Vulkan surface extension for this window system: " + lastGlfwError());
  return std::vector<std::string>(names, names + count);
}

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::create(const std::string& title, int width, int height) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) return makeError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                                          " window: " + lastGlfwError());
  std::unique_ptr<GlfwWindow> w(new GlfwWindow());
  w->window_ = window;
  glfwSetWindowUserPointer(window, w.get());
  glfwSetKeyCallback(window, [](GLFWwindow* handle, int key, int, int action, int mods) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::Key;
    e.key = key;
    e.action = action;
    e.mods = mods;
    owner(handle)->events_.push_back(std::move(e));
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* handle, int button, int action, int mods) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::MouseButton;
    e.key = button;
    e.action = action;
    e.mods = mods;
    double x = 0, y = 0;
    glfwGetCursorPos(handle, &x, &y);
    e.position = {static_cast<float>(x), static_cast<float>(y)};
    owner(handle)->events_.push_back(std::move(e));
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* handle, double x, double y) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::CursorMove;
    e.position = {static_cast<float>(x), static_cast<float>(y)};
    owner(handle)->events_.push_back(std::move(e));
  });
  glfwSetScrollCallback(window, [](GLFWwindow* handle, double x, double y) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::Scroll;
    e.position = {static_cast<float>(x), static_cast<float>(y)};
    owner(handle)->events_.push_back(std::move(e));
  });
  glfwSetDropCallback(window, [](GLFWwindow* handle, int count, const char** paths) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::Drop;
    for (int i = 0; i < count; ++i) e.paths.emplace_back(paths[i]);
    owner(handle)->events_.push_back(std::move(e));
  });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* handle, int, int) {
    WindowEvent e;
    e.kind = WindowEvent::Kind::Resize;
    owner(handle)->events_.push_back(std::move(e));
  });
  return w;
}

GlfwWindow::~GlfwWindow() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
}

Result<gpu::Surface> GlfwWindow::createSurface(const gpu::Instance& instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance.get(), window_, nullptr, &surface);
  if (result != VK_SUCCESS) {
    return makeError("cannot create a Vulkan surface for the window (VkResult " + std::to_string(result) +
                     "): " + lastGlfwError());
  }
  return gpu::Surface(instance.get(), surface);
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void GlfwWindow::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

VkExtent2D GlfwWindow::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {static_cast<uint32_t>(std::max(w, 0)), static_cast<uint32_t>(std::max(h, 0))};
}

glm::vec2 GlfwWindow::windowSize() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return {static_cast<float>(w), static_cast<float>(h)};
}

void GlfwWindow::pollEvents() { glfwPollEvents(); }

std::vector<WindowEvent> GlfwWindow::takeEvents() { return std::exchange(events_, {}); }

}  // namespace skinview::viewer
