#include "app/viewer/imgui_layer.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::viewer {
namespace {

PFN_vkVoidFunction loadFunction(const char* name, void* instance) {
  return vkGetInstanceProcAddr(static_cast<VkInstance>(instance), name);
}

// ImGui's back end reports each VkResult here; anything but success is a bug
// of ours or the driver's, reported like every other failed call.
void checkImGuiResult(VkResult result) {
  if (result != VK_SUCCESS) gpu::checkVkResult(result, {VK_SUCCESS}, "ImGui Vulkan back end", __FILE__, __LINE__);
}

}  // namespace

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(const gpu::Instance& instance, const gpu::Device& device,
                                                       GLFWwindow* window, const gpu::PassInfo& pass,
                                                       uint32_t imageCount) {
  std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
  if (!ImGui_ImplVulkan_LoadFunctions(loadFunction, instance.get())) {
    return makeError("Dear ImGui's Vulkan back end could not load its Vulkan functions");
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini written into the working folder
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForVulkan(window, true)) return makeError("Dear ImGui's GLFW back end failed to start");

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo poolInfo{};
  poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  poolInfo.maxSets = 16;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  layer->pool_ = gpu::DescriptorPool(device, pool);

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = instance.get();
  info.PhysicalDevice = device.physical();
  info.Device = device.get();
  info.QueueFamily = device.graphicsQueueFamily();
  info.Queue = device.graphicsQueue();
  info.PipelineCache = device.pipelineCache();
  info.DescriptorPool = layer->pool_;
  info.Subpass = 0;
  info.MinImageCount = std::max(imageCount, 2u);
  info.ImageCount = std::max(imageCount, 2u);
  info.MSAASamples = pass.samples;
  info.CheckVkResultFn = checkImGuiResult;
  if (!ImGui_ImplVulkan_Init(&info, pass.renderPass)) {
    ImGui_ImplGlfw_Shutdown();
    return makeError("Dear ImGui's Vulkan back end failed to start");
  }
  layer->initialised_ = true;

  gpu::CommandPool commandPool = gpu::createCommandPool(device);
  VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, commandPool);
  gpu::Fence fence = gpu::createFence(device);
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  ImGui_ImplVulkan_CreateFontsTexture(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  gpu::submitAndWait(device, cmd, fence);
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return layer;
}

ImGuiLayer::~ImGuiLayer() {
  if (initialised_) {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::render(VkCommandBuffer cmd) {
  ImGui::Render();
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void ImGuiLayer::discardFrame() { ImGui::EndFrame(); }

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace skinview::viewer
