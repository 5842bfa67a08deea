#pragma once
// The Dear ImGui panel (animation list, timeline, speed, toggles, live
// figures) and the help overlay (F1: every key of keyBindings()). Both edit
// the ViewerState directly, through the same functions the keys use.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "app/viewer/viewer_controls.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::viewer {

struct PanelFigures {
  double framesPerSecond = 0.0;    // smoothed over the last frames
  double frameMilliseconds = 0.0;  // CPU time of a frame's work (pose, record, submit)
  size_t vertices = 0;
  uint32_t bones = 0;
  size_t batches = 0;              // GPU draws (batches or submeshes)
  std::string skinning;            // SceneRenderer::skinningDescription
  // The largest distance between the GPU-skinned and the CPU reference
  // positions of the current frame (model units), when measured.
  std::optional<double> maxVertexError;
  // The current frame's morph weights (every set's, concatenated; empty
  // without morph targets).
  std::vector<float> morphWeights;
};

// Builds the panel and the help overlay for this ImGui frame (between
// ImGuiLayer::beginFrame and render).
void drawPanel(ViewerState& state, const SceneFacts& facts, const PanelFigures& figures,
               const scene::SkinnedRuntime& runtime);

}  // namespace skinview::viewer
