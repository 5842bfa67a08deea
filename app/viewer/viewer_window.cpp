#include "app/viewer/viewer_window.hpp"

#include "app/viewer/window_recording.hpp"

#include <algorithm>
#include <limits>
#include <chrono>
#include <cstring>
#include <memory>
#include <type_traits>
#include <variant>
#include <vector>

#include <GLFW/glfw3.h>
#include <fmt/core.h>

#include "app/exit_codes.hpp"
#include "app/viewer/glfw_window.hpp"
#include "app/viewer/imgui_layer.hpp"
#include "app/viewer/viewer_controls.hpp"
#include "app/viewer/viewer_input.hpp"
#include "app/viewer/viewer_model.hpp"
#include "app/viewer/viewer_panel.hpp"
#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/swapchain.hpp"
#include "engine/image/png_io.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/render/vs_skin_capture.hpp"
#include "engine/vsskin/output_check.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// The camera's vertical field of view: `skinview render`'s default.
constexpr float kFovYDegrees = 40.0f;

// What one frame in flight needs: its command buffer, the fence it signals,
// and the semaphore the acquire signals.
struct FrameSync {
  gpu::CommandPool pool;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  gpu::Fence fence;  // unsignalled at first: waited for only after a submit
  gpu::Semaphore imageAvailable;
  bool submitted = false;
};

class Viewer {
 public:
  Viewer(const ViewerOptions& options, const app::GlobalOptions& global) : options_(options), global_(global) {}
  app::Outcome run();

 private:
  Result<void> open();
  Result<void> buildRenderer();
  void handleWindowEvents(bool scripted);
  void apply(const ScriptAction& action);
  Result<void> applyRequests();
  void measureSkinningError();
  // Recomputes bounds_ for the current animation; true when they changed.
  Result<bool> updateFraming();
  bool drawFrame(bool screenshot, const std::filesystem::path& screenshotPath);
  // The frame drawFrame copied (waits for its submission): RGBA, opaque.
  image::Rgba8Image readBackFrame(VkExtent2D extent);
  Result<void> writeScreenshot(const std::filesystem::path& path, VkExtent2D extent);
  std::filesystem::path nextScreenshotPath();
  // F9: starts a recording, or finishes the one running; prints what it did.
  void toggleRecording();
  void stopRecording(const std::string& why = {});
  void printRecordingResult(const Result<std::string>& line);

  const ViewerOptions& options_;
  const app::GlobalOptions& global_;
  // Members in creation order; destroyed in reverse (renderer before device,
  // swapchain before surface, surface before instance, window last).
  std::unique_ptr<GlfwLibrary> glfw_;
  std::unique_ptr<GlfwWindow> window_;
  std::optional<gpu::GpuContext> gpu_;
  gpu::Surface surface_;
  std::optional<gpu::SwapchainTarget> swapchain_;
  std::unique_ptr<ImGuiLayer> imgui_;
  FrameSync sync_;
  gpu::BufferResource readback_;  // screenshots: the swapchain image's bytes
  std::optional<LoadedModel> model_;
  // Every core for the work split by vertices (framing bounds, CPU skinning
  // of a large mesh); before scene_, which uses it.
  WorkerPool pool_{WorkerPool::availableCores()};
  std::optional<render::SceneRenderer> scene_;
  // The GPU-vs-CPU error figure's capture of model_'s shader, made on first use
  // and kept until the model changes (no pipeline per measurement).
  std::optional<render::VsSkinCapture> capture_;
  // What the camera frames: the current animation's framingBounds, as
  // `skinview render` frames it (recomputed when the animation changes).
  scene::Bounds bounds_;
  std::optional<size_t> boundsAnimation_;
  bool boundsValid_ = false;
  ViewerState state_;
  ViewerState built_;  // the state scene_ was built for (weights bone, skinning path)
  DragTracker drag_;
  PanelFigures figures_;
  std::filesystem::path screenshotPath_;
  std::optional<std::filesystem::path> scriptScreenshotPath_;
  int screenshotCounter_ = 0;
  WindowRecording recording_{options_.screenshotFolder, options_.recordFormat, options_.recordFps};  // F9
  bool resizePending_ = false;
  // kExitFailure once a reported error (a frame, a screenshot) failed the run.
  app::ExitCode exitCode_ = app::kExitOk;
};

Result<void> Viewer::open() {
  Result<std::unique_ptr<GlfwLibrary>> glfw = GlfwLibrary::init();
  if (!glfw) return glfw.failure();
  glfw_ = std::move(glfw).value();
  Result<std::vector<std::string>> extensions = GlfwLibrary::requiredInstanceExtensions();
  if (!extensions) return extensions.failure();

  Result<LoadedModel> model = loadModel(options_.model, options_.shader, &pool_);
  if (!model) return model.failure();
  model_ = std::move(model).value();

  Result<std::unique_ptr<GlfwWindow>> window = GlfwWindow::create(
      "skinview - " + model_->label, static_cast<int>(options_.width), static_cast<int>(options_.height));
  if (!window) return window.failure();
  window_ = std::move(window).value();

  gpu::FeatureRequirements features;
  features.fillModeNonSolid = true;                // the wireframe toggle
  features.vertexPipelineStoresAndAtomics = true;  // the GPU-vs-CPU error figure captures positions
  Result<gpu::GpuContext> gpu = app::openGpu(global_, features, *extensions, {VK_KHR_SWAPCHAIN_EXTENSION_NAME});
  if (!gpu) return gpu.failure();
  gpu_.emplace(std::move(gpu).value());
  const gpu::Device& device = gpu_->device;
  Result<gpu::Surface> surface = window_->createSurface(gpu_->instance);
  if (!surface) return surface.failure();
  surface_ = std::move(surface).value();

  gpu::SwapchainOptions swapchainOptions;
  swapchainOptions.vsync = options_.vsync;
  Result<VkSampleCountFlagBits> samples = gpu::sampleCountFlag(device, options_.msaa);
  if (!samples) return makeError("--msaa: " + samples.error());
  swapchainOptions.samples = *samples;
  Result<gpu::SwapchainTarget> swapchain =
      gpu::SwapchainTarget::create(device, surface_, window_->framebufferSize(), swapchainOptions);
  if (!swapchain) return swapchain.failure();
  swapchain_.emplace(std::move(swapchain).value());

  Result<std::unique_ptr<ImGuiLayer>> imgui =
      ImGuiLayer::create(gpu_->instance, device, window_->handle(), swapchain_->passInfo(), swapchain_->imageCount());
  if (!imgui) return imgui.failure();
  imgui_ = std::move(imgui).value();

  sync_.pool = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  sync_.cmd = gpu::allocateCommandBuffer(device, sync_.pool);
  sync_.fence = gpu::createFence(device);
  sync_.imageAvailable = gpu::createSemaphore(device);

  state_ = initialViewerState(model_->facts, !options_.paused);
  state_.gpuSkinning = options_.gpuSkinning && model_->shader.has_value();
  if (options_.gpuSkinning && !model_->shader) {
    app::printMessage(app::MessageLevel::Error, "no GPU skinning for this model: " + model_->shaderProblem);
  }
  if (!options_.anim.empty()) {
    Result<size_t> found = app::findAnimation(*model_->runtime, options_.anim);
    if (!found) return found.failure();
    selectAnimation(state_, *found, model_->facts);
  }
  return buildRenderer();
}

Result<bool> Viewer::updateFraming() {
  const std::optional<size_t> animation = animationFor(state_);
  if (boundsValid_ && animation == boundsAnimation_) return false;
  Result<scene::Bounds> bounds = scene::framingBounds(*model_->runtime, animation, &pool_);
  if (!bounds) return bounds.failure();
  bounds_ = *bounds;
  boundsAnimation_ = animation;
  boundsValid_ = true;
  return true;
}

Result<void> Viewer::buildRenderer() {
  if (auto framed = updateFraming(); !framed) return framed.failure();
  const gpu::Device& device = gpu_->device;
  VK_CHECK(vkDeviceWaitIdle(device));
  scene_.reset();
  render::SceneRendererDesc desc;
  desc.pass = swapchain_->passInfo();
  desc.skinning = skinningFor(state_);
  if (desc.skinning == render::SkinningPath::Gpu) desc.shader = *model_->shader;
  desc.look = lookFor(state_, options_.background);
  desc.look.vsLinearLight = options_.vsLinearLight;
  desc.bounds = bounds_;
  desc.overlaysSwitchable = true;
  desc.pool = &pool_;
  const scene::SkinnedRuntime& drawn =
      desc.skinning == render::SkinningPath::Gpu ? model_->vsSide() : *model_->runtime;
  Result<render::SceneRenderer> scene = render::SceneRenderer::create(device, drawn, desc);
  if (!scene) return scene.failure();
  scene_.emplace(std::move(scene).value());
  built_ = state_;
  figures_.skinning = scene_->skinningDescription();
  figures_.vertices = scene_->vertexCount();
  figures_.bones = model_->runtime->skeleton.boneCount();
  figures_.batches = scene_->batchCount();
  return {};
}

std::filesystem::path Viewer::nextScreenshotPath() {
  return options_.screenshotFolder / fmt::format("skinview-{:03}.png", ++screenshotCounter_);
}

void Viewer::apply(const ScriptAction& action) {
  const ViewGeometry geometry{window_->windowSize(), bounds_, kFovYDegrees};
  std::visit(
      [&](const auto& e) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, KeyEvent>) {
          applyKey(state_, e.key, e.modifiers, model_->facts);
        } else if constexpr (std::is_same_v<E, MouseDownEvent>) {
          drag_.press(e.button, e.position, e.modifiers);
        } else if constexpr (std::is_same_v<E, MouseMoveEvent>) {
          if (auto d = drag_.move(e.position)) applyDrag(state_, d->button, d->modifiers, d->deltaPixels, geometry);
        } else if constexpr (std::is_same_v<E, MouseUpEvent>) {
          if (auto d = drag_.release(e.button, e.position)) {
            applyDrag(state_, d->button, d->modifiers, d->deltaPixels, geometry);
          }
        } else if constexpr (std::is_same_v<E, ScrollEvent>) {
          applyScroll(state_, e.steps);
        } else if constexpr (std::is_same_v<E, DropEvent>) {
          const std::filesystem::path paths[] = {e.path};
          applyDrop(state_, paths);
        } else if constexpr (std::is_same_v<E, ResizeEvent>) {
          window_->setSize(static_cast<int>(e.width), static_cast<int>(e.height));
          resizePending_ = true;
        } else if constexpr (std::is_same_v<E, ScreenshotEvent>) {
          state_.screenshotRequested = true;
          scriptScreenshotPath_ = e.path;
        } else if constexpr (std::is_same_v<E, QuitEvent>) {
          state_.quitRequested = true;
        }
      },
      action);
}

void Viewer::handleWindowEvents(bool scripted) {
  window_->pollEvents();
  for (const WindowEvent& e : window_->takeEvents()) {
    if (e.kind == WindowEvent::Kind::Resize) {
      resizePending_ = true;
      continue;
    }
    if (scripted) continue;  // the script is the only input
    // The panel takes what is over it (sliders, checkboxes).
    const bool mouse = e.kind == WindowEvent::Kind::MouseButton || e.kind == WindowEvent::Kind::Scroll;
    if (mouse && imgui_->wantsMouse() && !drag_.dragging()) continue;
    if (e.kind == WindowEvent::Kind::Key && imgui_->wantsKeyboard()) continue;
    if (std::optional<ScriptAction> input = mapWindowEvent(e)) apply(*input);
  }
  if (window_->shouldClose()) state_.quitRequested = true;
}

// Acts on what the inputs changed: a dropped model, a new weights bone or
// skinning path (a new SceneRenderer), the overlays (switched in place).
Result<void> Viewer::applyRequests() {
  if (state_.reloadModel) {
    // The dropped file loads under the command line's options, so the same
    // rule on external files holds: a glTF's URIs stay inside the dropped
    // file's own folder unless --allow-external-files was given.
    app::ModelArguments arguments = options_.model;
    arguments.path = state_.reloadModel->string();
    state_.reloadModel.reset();
    Result<LoadedModel> model = loadModel(arguments, options_.shader, &pool_);
    if (!model) {
      // A bad drop is reported and the current model stays.
      app::printMessage(app::MessageLevel::Error, model.error());
    } else {
      VK_CHECK(vkDeviceWaitIdle(gpu_->device));
      scene_.reset();
      capture_.reset();
      model_ = std::move(model).value();
      boundsValid_ = false;
      const ViewerState previous = state_;
      state_ = initialViewerState(model_->facts, previous.playing);
      state_.panelVisible = previous.panelVisible;
      state_.gpuSkinning = previous.gpuSkinning && model_->shader.has_value();
      window_->setTitle("skinview - " + model_->label);
      fmt::print("opened {}\n", model_->label);
      return buildRenderer();
    }
  }
  if (state_.gpuSkinning && !model_->shader) state_.gpuSkinning = false;
  // A new framing (another animation, the bind pose) moves the grid too:
  // SceneRenderer places it at creation.
  Result<bool> framed = updateFraming();
  if (!framed) return framed.failure();
  if (*framed) return buildRenderer();
  if (state_.weightsBone != built_.weightsBone || state_.gpuSkinning != built_.gpuSkinning) return buildRenderer();
  const bool wireframe = state_.wireframe && scene_->wireframeAvailable();
  return scene_->setOverlays(state_.skeleton, wireframe, state_.grid);
}

bool Viewer::drawFrame(bool screenshot, const std::filesystem::path& screenshotPath) {
  const gpu::Device& device = gpu_->device;
  if (sync_.submitted) {
    const VkFence fence = sync_.fence;
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, gpu::kSubmitTimeoutNs));
    sync_.submitted = false;
  }
  if (resizePending_ || !swapchain_->ready()) {
    swapchain_->recreate(window_->framebufferSize());
    resizePending_ = false;
    if (!swapchain_->ready()) return false;  // minimised
  }
  const VkExtent2D extent = swapchain_->extent();
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const view::OrbitCamera camera = cameraFor(state_, bounds_, aspect, kFovYDegrees);
  if (auto prepared = scene_->prepareFrame(animationFor(state_), static_cast<float>(state_.seconds), camera, aspect);
      !prepared) {
    app::printMessage(app::MessageLevel::Error, prepared.error());
    exitCode_ = app::kExitFailure;
    state_.quitRequested = true;
    return false;
  }
  const std::span<const float> weights = scene_->morphWeights();
  figures_.morphWeights.assign(weights.begin(), weights.end());  // reuses its storage after the first frame

  const gpu::AcquiredImage acquired = swapchain_->acquire(sync_.imageAvailable);
  if (!acquired.index) {
    resizePending_ = true;
    return false;
  }
  const uint32_t index = *acquired.index;

  // Screenshots and recordings hold the scene alone: while recording the
  // panel and the help are hidden.
  const bool capture = screenshot || recording_.running();
  const bool withPanel = !capture && state_.panelVisible;
  imgui_->beginFrame();
  drawPanel(state_, model_->facts, figures_, *model_->runtime);
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(sync_.cmd, &begin));
  VkClearValue clears[2]{};
  const glm::vec4& bg = options_.background;
  clears[0].color = {{bg.r, bg.g, bg.b, bg.a}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo pass{};
  pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  pass.renderPass = swapchain_->renderPass();
  pass.framebuffer = swapchain_->framebuffer(index);
  pass.renderArea = {{0, 0}, extent};
  pass.clearValueCount = 2;
  pass.pClearValues = clears;
  vkCmdBeginRenderPass(sync_.cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  scene_->record(sync_.cmd, extent);
  if (withPanel || (!capture && state_.helpVisible)) {
    imgui_->render(sync_.cmd);
  } else {
    imgui_->discardFrame();
  }
  vkCmdEndRenderPass(sync_.cmd);
  const bool copy = capture && swapchain_->copyable();
  if (copy) {
    const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (readback_.size < bytes) {
      readback_ = gpu::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::HostRead);
    }
    const VkImage image = swapchain_->image(index);
    gpu::recordImageTransition(sync_.cmd, image,
                               {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(sync_.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
    gpu::recordImageTransition(sync_.cmd, image,
                               {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                                VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0});
    gpu::recordHostReadBarrier(sync_.cmd, readback_.buffer);
  }
  VK_CHECK(vkEndCommandBuffer(sync_.cmd));

  const VkFence frameFence = sync_.fence;
  VK_CHECK(vkResetFences(device, 1, &frameFence));
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkSemaphore wait = sync_.imageAvailable;
  const VkSemaphore signal = swapchain_->renderFinished(index);
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &wait;
  submit.pWaitDstStageMask = &waitStage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &sync_.cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &signal;
  VK_CHECK(vkQueueSubmit(device.graphicsQueue(), 1, &submit, sync_.fence));
  sync_.submitted = true;
  if (!swapchain_->present(index, signal) || acquired.suboptimal) resizePending_ = true;

  if (screenshot) {
    if (!copy) {
      app::printMessage(app::MessageLevel::Error, "this surface's images cannot be copied: no screenshot");
    } else if (auto written = writeScreenshot(screenshotPath, extent); !written) {
      app::printMessage(app::MessageLevel::Error, written.error());
      exitCode_ = app::kExitFailure;
    } else {
      fmt::print("screenshot {} ({}x{})\n", screenshotPath.string(), extent.width, extent.height);
    }
  }
  return true;
}

image::Rgba8Image Viewer::readBackFrame(VkExtent2D extent) {
  const gpu::Device& device = gpu_->device;
  const VkFence fence = sync_.fence;
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, gpu::kSubmitTimeoutNs));
  image::Rgba8Image picture(extent.width, extent.height);
  std::memcpy(picture.pixels.data(), readback_.mapped, picture.pixels.size());
  if (swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM || swapchain_->format() == VK_FORMAT_B8G8R8A8_SRGB) {
    for (size_t p = 0; p < picture.pixelCount(); ++p) std::swap(picture.pixels[p * 4], picture.pixels[p * 4 + 2]);
  }
  // Presentation ignores alpha (opaque compositing); so do the files.
  for (size_t p = 0; p < picture.pixelCount(); ++p) picture.pixels[p * 4 + 3] = 255;
  return picture;
}

Result<void> Viewer::writeScreenshot(const std::filesystem::path& path, VkExtent2D extent) {
  const image::Rgba8Image picture = readBackFrame(extent);
  return image::writePng(path, picture, render::rendererMetadata(gpu_->device));
}

void Viewer::toggleRecording() {
  if (recording_.running()) {
    stopRecording();
    return;
  }
  if (!swapchain_->ready() || !swapchain_->copyable()) {
    app::printMessage(app::MessageLevel::Error, "this surface's images cannot be copied: no recording");
    return;
  }
  const VkExtent2D extent = swapchain_->extent();
  Result<std::filesystem::path> started = recording_.start(extent);
  if (!started) {
    app::printMessage(app::MessageLevel::Error, started.error());
    return;
  }
  fmt::print("recording {} ({}x{}, {} at {:g} fps; F9 stops)\n", started->string(), extent.width, extent.height,
             app::videoFormatDescription(options_.recordFormat), options_.recordFps);
}

void Viewer::printRecordingResult(const Result<std::string>& line) {
  if (!line) {
    app::printMessage(app::MessageLevel::Error, line.error());
    exitCode_ = app::kExitFailure;
  } else if (!line->empty()) {
    fmt::print("{}\n", *line);
  }
}

void Viewer::stopRecording(const std::string& why) { printRecordingResult(recording_.stop(why)); }

// The panel's GPU-vs-CPU figure: the vs_1_1 shader's positions, captured on
// the GPU, against the double-precision reference skinner, for the current
// pose. The capture waits for its own submission, so this runs about once a
// second rather than every frame.
void Viewer::measureSkinningError() {
  if (!state_.gpuSkinning || !model_->prepared) {
    figures_.maxVertexError.reset();
    return;
  }
  const std::optional<size_t> animation = animationFor(state_);
  const float t = static_cast<float>(state_.seconds);
  Result<std::vector<glm::mat4>> palette = scene::samplePalette(*model_->runtime, animation, t);
  Result<scene::PosedMesh> reference = scene::poseReference(*model_->runtime, animation, t);
  if (!palette || !reference) return;
  if (!capture_) {
    Result<render::VsSkinCapture> made = render::VsSkinCapture::create(gpu_->device, *model_->shader, *model_->prepared);
    if (!made) {
      figures_.maxVertexError.reset();
      return;
    }
    capture_.emplace(std::move(made).value());
  }
  // With morph targets the shader is fed the frame's morphed bind pose, as
  // the scene renderer feeds it.
  const scene::SkinnedRuntime& vsSide = model_->vsSide();
  if (vsSide.morphed()) {
    Result<std::vector<float>> weights = scene::sampleMorphWeights(vsSide, animation, t);
    scene::MorphedBind bind(vsSide);
    if (!weights || !bind.apply(*weights)) return;
    vsskin::VertexStream stream = model_->prepared->stream;
    if (!vsskin::writeBindVertices(stream, model_->prepared->batched, bind.positions(), bind.normals())) return;
    capture_->setVertices(stream.bytes);
  }
  const std::span<const render::CaptureRecord> captured = capture_->run(*palette, vsskin::SceneConstants{});
  figures_.maxVertexError = vsskin::checkPositions(captured, model_->prepared->batched.sourceVertex, reference->positions,
                                                   std::numeric_limits<double>::infinity())
                               .max;
}

app::Outcome Viewer::run() {
  if (auto opened = open(); !opened) {
    app::Outcome failed = app::Outcome::failure(opened.error());
    return gpu_ ? app::finish(gpu_->instance, std::move(failed)) : failed;
  }
  std::optional<ScriptPlayer> player;
  if (options_.script) player.emplace(*options_.script);
  const auto start = Clock::now();
  auto last = start;
  uint64_t frame = 0, drawn = 0;
  double frameSecondsSum = 0.0;
  while (!state_.quitRequested) {
    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - last).count();
    last = now;
    handleWindowEvents(player.has_value());
    if (player) {
      if (frame > 0) advanceTime(state_, kScriptFrameSeconds, model_->facts);
      for (const ScriptEvent& e : player->takeDue(ScriptPlayer::clockAtFrame(frame))) apply(e.action);
    } else {
      advanceTime(state_, wall, model_->facts);
    }
    if (auto applied = applyRequests(); !applied) {
      app::printMessage(app::MessageLevel::Error, applied.error());
      exitCode_ = app::kExitFailure;
      break;
    }
    if (state_.recordingToggleRequested) {
      state_.recordingToggleRequested = false;
      toggleRecording();
    }
    const bool screenshot = state_.screenshotRequested;
    // A script's screenshot names its file; F12 (or the panel) numbers them.
    if (screenshot) screenshotPath_ = scriptScreenshotPath_ ? *scriptScreenshotPath_ : nextScreenshotPath();
    scriptScreenshotPath_.reset();
    state_.screenshotRequested = false;
    const auto frameStart = Clock::now();
    if (drawFrame(screenshot, screenshotPath_)) {
      ++drawn;
      // The recording's clock: the script's simulated one, else the wall.
      const VkExtent2D extent = swapchain_->extent();
      Result<std::optional<std::string>> recorded =
          recording_.frame(extent, player ? kScriptFrameSeconds : wall, [&] { return readBackFrame(extent); });
      if (!recorded) {
        printRecordingResult(recorded.failure());
      } else if (*recorded) {
        printRecordingResult(**recorded);
      }
      frameSecondsSum += std::chrono::duration<double>(Clock::now() - frameStart).count();
    } else if (!player) {
      glfwWaitEventsTimeout(0.05);  // minimised: do not spin
    }
    figures_.framesPerSecond = wall > 0.0 ? 0.9 * figures_.framesPerSecond + 0.1 / wall : figures_.framesPerSecond;
    if (frame % 60 == 0) measureSkinningError();
    figures_.frameMilliseconds = drawn ? 1000.0 * frameSecondsSum / static_cast<double>(drawn) : 0.0;
    ++frame;
    if (player && player->finished() && !state_.screenshotRequested) state_.quitRequested = true;
  }
  VK_CHECK(vkDeviceWaitIdle(gpu_->device));
  stopRecording("the viewer closed");
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  fmt::print("viewer: {} frames drawn in {:.2f} s ({:.1f} frames/s, {:.2f} ms of CPU per frame) at {}x{} on {}{}\n",
             drawn, seconds, static_cast<double>(drawn) / std::max(seconds, 1e-9), figures_.frameMilliseconds,
             swapchain_->extent().width, swapchain_->extent().height, gpu_->device.info().name,
             figures_.maxVertexError ? fmt::format("; GPU vs CPU max vertex error {:.2e}", *figures_.maxVertexError)
                                     : std::string());
  return app::finish(*gpu_, exitCode_);
}

}  // namespace
}  // namespace skinview::viewer

namespace skinview::viewer {

app::Outcome runViewer(const ViewerOptions& options, const app::GlobalOptions& global) {
  Viewer viewer(options, global);
  return viewer.run();
}

}  // namespace skinview::viewer
