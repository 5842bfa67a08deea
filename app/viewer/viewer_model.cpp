#include "app/viewer/viewer_model.hpp"

#include <utility>

#include "app/messages.hpp"

namespace skinview::viewer {

Result<LoadedModel> loadModel(const app::ModelArguments& arguments, const app::ShaderArguments& shaderArguments,
                              WorkerPool* pool) {
  Result<app::ModelSource> source = app::loadModelArgument(arguments, pool);
  if (!source) return source.failure();
  app::printImportNotes(*source);
  // The model's indices, morph targets and textures move into the runtime.
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(std::move(source->model));
  if (!runtime) return makeError(source->label + ": " + runtime.error());
  LoadedModel m;
  m.label = source->label;
  m.runtime = std::make_unique<scene::SkinnedRuntime>(std::move(runtime).value());
  if (std::optional<app::VsSkinInfluences> limited = app::limitForVsSkin(*m.runtime)) {
    app::printNote(m.label + ": " + limited->note);
    m.vsRuntime = std::make_unique<scene::SkinnedRuntime>(std::move(limited->runtime));
  }
  Result<vsskin::SkinningShader> shader = app::loadShaderArgument(shaderArguments, m.vsSide());
  if (shader) {
    Result<vsskin::PreparedMesh> prepared = vsskin::prepareMesh(*shader, m.vsSide());
    if (prepared) {
      m.shader = std::move(shader).value();
      m.prepared = std::move(prepared).value();
    } else {
      m.shaderProblem = prepared.error();
    }
  } else {
    m.shaderProblem = shader.error();
  }
  m.facts = sceneFactsFor(*m.runtime, m.shader.has_value());
  return m;
}

}  // namespace skinview::viewer
