#pragma once
// The Dear ImGui panel of the viewer: Debian's Dear ImGui 1.86 with its GLFW
// back end (from libimgui-dev's library) and its Vulkan back end (compiled
// here from the sources Debian ships under /usr/share/doc/libimgui-dev, with
// IMGUI_IMPL_VULKAN_NO_PROTOTYPES so that it calls Vulkan through our loader).
// Drawn into the window's pass after the scene.
#include <vulkan/vulkan.h>

#include <memory>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/instance.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/util/result.hpp"

struct GLFWwindow;

namespace skinview::viewer {

class ImGuiLayer {
 public:
  // One per process (ImGui's back ends keep global state). Installs ImGui's
  // GLFW callbacks, which chain to the ones the window already has. Uploads
  // the font with one submission it waits for.
  static Result<std::unique_ptr<ImGuiLayer>> create(const gpu::Instance& instance, const gpu::Device& device,
                                                    GLFWwindow* window, const gpu::PassInfo& pass,
                                                    uint32_t imageCount);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts a frame: ImGui:: calls build the panel until render().
  void beginFrame();
  // Ends the frame and records its draws (inside the pass).
  void render(VkCommandBuffer cmd);
  // Ends the frame without drawing it (a screenshot frame shows the scene only).
  void discardFrame();

  // Whether ImGui uses the mouse or keyboard now (the cursor is over the
  // panel, a text field has focus): the viewer then leaves the event alone.
  bool wantsMouse() const;
  bool wantsKeyboard() const;

 private:
  ImGuiLayer() = default;
  gpu::DescriptorPool pool_;
  bool initialised_ = false;
};

}  // namespace skinview::viewer
