#include "app/viewer/viewer_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

#include <fmt/core.h>

namespace skinview::viewer {
namespace {

void drawHelp(ViewerState& state) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Keys (F1 closes)", &state.helpVisible,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    for (const std::string& line : helpLines()) ImGui::TextUnformatted(line.c_str());
    ImGui::Separator();
    ImGui::TextUnformatted("Mouse: left drag orbits, middle drag (or Shift+left) pans, wheel zooms, right drag zooms");
    ImGui::TextUnformatted("Drop a model file on the window to open it.");
  }
  ImGui::End();
}

// The current morph weights, set by set, as bars (the first kShown).
void drawMorphWeights(const scene::SkinnedRuntime& runtime, const std::vector<float>& weights) {
  if (!runtime.morphed() || weights.size() != runtime.morphWeightCount()) return;
  if (!ImGui::CollapsingHeader("morph weights", ImGuiTreeNodeFlags_DefaultOpen)) return;
  constexpr size_t kShown = 24;
  size_t shown = 0;
  for (size_t s = 0; s < runtime.morphs.size(); ++s) {
    const scene::MorphSet& set = runtime.morphs[s];
    ImGui::TextUnformatted(set.name.c_str());
    for (size_t t = 0; t < set.targets.size() && shown < kShown; ++t, ++shown) {
      const float w = weights[runtime.morphWeightOffsets[s] + t];
      const std::string label = fmt::format("{} {:.2f}", set.targets[t].name, static_cast<double>(w));
      ImGui::ProgressBar(std::clamp(w, 0.0f, 1.0f), ImVec2(-1.0f, 0.0f), label.c_str());
    }
  }
  if (shown < weights.size()) ImGui::TextDisabled("... and %zu more", weights.size() - shown);
}

}  // namespace

void drawPanel(ViewerState& state, const SceneFacts& facts, const PanelFigures& figures,
               const scene::SkinnedRuntime& runtime) {
  if (state.helpVisible) drawHelp(state);
  if (!state.panelVisible) return;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("skinview (Tab hides, F1 keys)", &state.panelVisible)) {
    ImGui::End();
    return;
  }
  // Animation list and timeline.
  if (!facts.animations.empty()) {
    const size_t current = state.animation.value_or(0);
    if (ImGui::BeginCombo("animation", facts.animations[current].name.c_str())) {
      for (size_t a = 0; a < facts.animations.size(); ++a) {
        const std::string label = fmt::format("{} {}", a, facts.animations[a].name);
        if (ImGui::Selectable(label.c_str(), a == current)) selectAnimation(state, a, facts);
      }
      ImGui::EndCombo();
    }
    float seconds = static_cast<float>(state.seconds);
    const float duration = static_cast<float>(durationOf(state, facts));
    if (ImGui::SliderFloat("time (s)", &seconds, 0.0f, duration, "%.3f")) {
      scrubTo(state, static_cast<double>(seconds), facts);
      state.playing = false;
    }
    if (ImGui::Button(state.playing ? "pause" : "play")) applyAction(state, Action::TogglePlay, facts);
    ImGui::SameLine();
    if (ImGui::Button("<")) applyAction(state, Action::StepBack, facts);
    ImGui::SameLine();
    if (ImGui::Button(">")) applyAction(state, Action::StepForward, facts);
    ImGui::SameLine();
    if (ImGui::SliderInt("speed 2^n", &state.speedExponent, kMinSpeedExponent, kMaxSpeedExponent)) {
      state.playing = true;
    }
  } else {
    ImGui::TextUnformatted("no animations: the bind pose");
  }
  // Toggles.
  ImGui::Checkbox("skeleton (B)", &state.skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe (W)", &state.wireframe);
  ImGui::Checkbox("grid (G)", &state.grid);
  ImGui::SameLine();
  ImGui::Checkbox("bind pose (P)", &state.bindPose);
  const std::string weights =
      state.weightsBone ? fmt::format("{} {}", *state.weightsBone, runtime.skeleton.names[*state.weightsBone]) : "off";
  if (ImGui::BeginCombo("weights (H)", weights.c_str())) {
    if (ImGui::Selectable("off", !state.weightsBone)) state.weightsBone.reset();
    for (uint32_t bone : facts.weightsBones) {
      const std::string label = fmt::format("{} {}", bone, runtime.skeleton.names[bone]);
      if (ImGui::Selectable(label.c_str(), state.weightsBone == bone)) state.weightsBone = bone;
    }
    ImGui::EndCombo();
  }
  if (facts.gpuSkinningAvailable) {
    ImGui::Checkbox("GPU skinning, vs_1_1 (C)", &state.gpuSkinning);
  } else {
    ImGui::TextDisabled("GPU skinning: no shader fits this model");
  }
  if (ImGui::Button("screenshot (F12)")) state.screenshotRequested = true;
  ImGui::SameLine();
  if (ImGui::Button("record (F9)")) state.recordingToggleRequested = true;
  // Live figures.
  ImGui::Separator();
  ImGui::Text("%.1f frames/s, %.2f ms per frame", figures.framesPerSecond, figures.frameMilliseconds);
  ImGui::Text("%zu vertices, %u bones, %zu draws", figures.vertices, figures.bones, figures.batches);
  ImGui::TextWrapped("skinned on the %s", figures.skinning.c_str());
  if (figures.maxVertexError) {
    ImGui::Text("GPU vs CPU max vertex error: %.3g", *figures.maxVertexError);
  } else {
    ImGui::TextDisabled("GPU vs CPU max vertex error: with GPU skinning");
  }
  drawMorphWeights(runtime, figures.morphWeights);
  ImGui::End();
}

}  // namespace skinview::viewer
