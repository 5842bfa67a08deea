#pragma once
// The model the viewer shows: its runtime, the runtime the vs_1_1 path draws
// (at most eight influences a vertex), the vs_1_1 shader and its prepared
// batches when the model can be skinned on the GPU, and the facts the panel
// shows. Loaded at start and again for every model the window opens.
#include <memory>
#include <optional>
#include <string>

#include "app/model_source.hpp"
#include "app/shader_source.hpp"
#include "app/viewer/viewer_controls.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"
#include "engine/vsskin/skinning_shader.hpp"

namespace skinview::viewer {

// The loaded model and what the frame code needs of it.
struct LoadedModel {
  std::string label;
  std::unique_ptr<scene::SkinnedRuntime> runtime;  // stable address: SceneRenderer copies, PoseSampler points
  // What the vs_1_1 path draws when a vertex has more than eight influences
  // (app::limitForVsSkin); null: `runtime` itself.
  std::unique_ptr<scene::SkinnedRuntime> vsRuntime;
  const scene::SkinnedRuntime& vsSide() const { return vsRuntime ? *vsRuntime : *runtime; }
  std::optional<vsskin::SkinningShader> shader;   // empty: no GPU skinning for this model
  std::optional<vsskin::PreparedMesh> prepared;   // the shader's stream and batches, for the error figure
  std::string shaderProblem;                       // why, when empty
  SceneFacts facts;
};

// Loads `arguments`' model (import notes printed) and builds its runtime;
// the shader's problem, when it cannot skin the model, is kept in
// shaderProblem rather than failing the load. `pool` (not owned) decodes
// images; null: one thread.
Result<LoadedModel> loadModel(const app::ModelArguments& arguments, const app::ShaderArguments& shaderArguments,
                              WorkerPool* pool);

}  // namespace skinview::viewer
