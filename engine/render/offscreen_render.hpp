#pragma once
// Headless frames: render into an OffscreenTarget, wait, read the pixels back.
#include <vulkan/vulkan.h>

#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/image.hpp"
#include "engine/render/mesh_renderer.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"
#include "engine/view/defaults.hpp"

namespace skinview::render {

// Draws recorded inside a render pass of an OffscreenTarget: given the
// command buffer and the target's extent.
using DrawRecorder = std::function<void(VkCommandBuffer, VkExtent2D)>;

// Records one frame into `target` in `cmd`, a command buffer the caller has
// begun and will submit: the render pass (colour cleared to `clearColor`, RGBA
// in [0, 1], written as is: UNORM target; depth to 1), `record`'s draws in
// it, and the readback. Once the submission's fence has signalled,
// target.readPixelsInto gives the pixels. Several frames into different
// targets can so share one submission (render::SkinningCheck's two pictures).
// With `readback` false the readback is left out: the pixels stay in the
// target's colour image (TRANSFER_SRC_OPTIMAL) for a later recordReadback.
// `slot`: which of the target's colour images the frame goes into.
void recordOffscreenFrame(VkCommandBuffer cmd, const gpu::OffscreenTarget& target, const DrawRecorder& record,
                          const glm::vec4& clearColor, bool readback = true, uint32_t slot = 0);

// Owns a target and, per slot of it, a command buffer and a fence. Frame k
// goes into slot k % slots; up to `slots` frames are on the device at once,
// waited for in the order they were submitted. With two, the device draws
// one frame while the host reads the one before and prepares the one after
// (a SceneRenderer with two frames in flight):
//   submit(frame 0); submit(frame 1);
//   for each frame i: wait() (frame i); read its pixels() while the device
//   draws frame i + 1; [pose and submit(frame i + 2)].
class OffscreenRenderer {
 public:
  // Fails with a readable reason when `size` is outside the documented or
  // device limits (see gpu::validateOffscreenExtent).
  // `samples` above 1: MSAA; `readback`: how the host reads the pixels;
  // `slots`: 1 or 2 colour images (see gpu::OffscreenTarget).
  static Result<OffscreenRenderer> create(const gpu::Device& device, VkExtent2D size,
                                          VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                                          gpu::OffscreenReadback readback = gpu::OffscreenReadback::Automatic,
                                          uint32_t slots = 1);

  OffscreenRenderer(OffscreenRenderer&& other) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&& other) noexcept;
  // Waits for the frames still on the device before their resources go.
  ~OffscreenRenderer();

  const gpu::OffscreenTarget& target() const { return target_; }

  // Records and submits one frame drawn by `mesh`, waits for it, returns its
  // pixels. `clearColor` is RGBA in [0, 1], written as is (UNORM target).
  image::Rgba8Image render(const MeshRenderer& mesh, const glm::vec4& clearColor);

  // The same with any recorder of draws for target().renderPass() (a
  // VsSkinRenderer, say): `record` is called inside the render pass.
  image::Rgba8Image render(const DrawRecorder& record, const glm::vec4& clearColor);
  // The same into `out` (reused when its size matches: no allocation).
  // `times`, when given, gets the stages "draw (record, submit, wait)" and
  // "readback (copy out of mapped memory)".
  void renderInto(const DrawRecorder& record, const glm::vec4& clearColor, image::Rgba8Image& out,
                  StageTimes* times = nullptr);
  // renderInto in parts, for a caller that frees what drew the frame before
  // its pixels are read (the last frame of `skinview render`). draw()
  // records, submits and waits for the frame (the stage "draw", after the
  // frames already on the device); with
  // `readback` false the pixels stay in the target's image until
  // copyToReadback() copies them into the readback buffer, in a submission of
  // its own, waited for (the stage "copy to the readback buffer"): the
  // buffer's memory is first written then, after what drew the frame is
  // gone; no frame may be on the device then (std::logic_error). A target
  // read in place has no readback buffer: copyToReadback does nothing. readInto
  // copies the pixels into `out` (the stage "readback").
  void draw(const DrawRecorder& record, const glm::vec4& clearColor, StageTimes* times = nullptr,
            bool readback = true);
  void copyToReadback(StageTimes* times = nullptr);
  void readInto(image::Rgba8Image& out, StageTimes* times = nullptr) const;
  // The last finished frame's pixels where they are, without a copy (a
  // consumer that converts them, a video's 4:2:0): valid until the next
  // submission into their slot (the next one with one slot, the one after
  // with two).
  image::Rgba8View pixels() const { return target_.pixels(finished_); }

  // draw() in two halves, for a caller that works while the device draws:
  // submit() records and submits a frame into the next slot without waiting
  // for the frames before it, unless that slot's previous frame is still on
  // the device (then it waits for that one first, the oldest); wait() waits
  // for the oldest frame on the device, which makes it the finished frame
  // (copyToReadback, readInto, pixels). Nothing to wait for: nothing done.
  void submit(const DrawRecorder& record, const glm::vec4& clearColor, bool readback = true);
  void wait();
  // The frames submitted and not yet waited for.
  uint32_t framesOnDevice() const { return pending_; }
  // wait() until none is; a wait that fails (device lost) forgets the frames
  // it could not wait for.
  void waitForAll() noexcept;

 private:
  OffscreenRenderer() = default;
  const gpu::Device* device_ = nullptr;  // not owned; outlives the renderer
  gpu::OffscreenTarget target_;
  gpu::CommandPool pool_;
  std::vector<VkCommandBuffer> commands_;  // one per slot; freed with pool_
  std::vector<gpu::Fence> fences_;         // one per slot
  uint32_t next_ = 0;      // the slot the next frame goes into
  uint32_t finished_ = 0;  // the slot of the last frame waited for
  uint32_t pending_ = 0;   // frames submitted and not yet waited for: the ones before next_
};

// What renderStill draws: the model at one moment, through the scene renderer
// of `skinview render` (`scene`: CPU or vs_1_1 skinning, look; its pass and
// bounds are filled in here), from a camera at these angles framing the
// model over the whole animation.
struct StillRequest {
  VkExtent2D size{640, 480};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::optional<size_t> animation;  // none: the bind pose
  float seconds = 0.0f;
  float azimuthDegrees = view::kDefaultAzimuthDegrees;
  float elevationDegrees = view::kDefaultElevationDegrees;
  float fovYDegrees = view::kDefaultFovYDegrees;
  // What the camera frames; empty: scene::framingBounds of the animation, as
  // `skinview render` frames it.
  std::optional<scene::Bounds> framing;
  SceneRendererDesc scene;
};

// One picture of `runtime` as `skinview render` makes it (OffscreenRenderer +
// SceneRenderer, the one frame path): the shortest way from a model to pixels
// for a program that embeds the engine. Errors as SceneRenderer::create and
// OffscreenRenderer::create give them.
Result<image::Rgba8Image> renderStill(const gpu::Device& device, const scene::SkinnedRuntime& runtime,
                                      const StillRequest& request);

// PNG text chunks that say what made an image: Software, Renderer (device
// name), Driver (driver name and info), Vulkan (device API version).
image::TextChunks rendererMetadata(const gpu::Device& device);

}  // namespace skinview::render
