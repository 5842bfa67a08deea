// skinview export-native [MODEL] --out FILE.skv.json: a model (by default the
// built-in arm) written in the native format. scripts/export-arm uses it to
// make assets/arm.skv.json.
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/output_path.hpp"
#include "engine/model/model_loader.hpp"
#include "engine/model/native_format.hpp"

namespace skinview::app {
namespace {

struct ExportArgs {
  ModelArguments model;
  std::string out;
};

}  // namespace

CommandRunner addExportNativeCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export-native", "Write a model (default: the built-in arm) in the native format");
  addModelArguments(*cmd, args->model);
  cmd->add_option("--out", args->out, "Output path, conventionally NAME.skv.json (missing folders are created)")
      ->required();

  return [args]() -> Outcome {
    Result<ModelSource> source = loadModelArgument(args->model);
    if (source) printImportNotes(*source);
    if (!source) {
      return Outcome::failure(source.error());
    }
    const std::filesystem::path out = args->out;
    if (auto ready = prepareOutput(out); !ready) {
      return Outcome::failure(ready.error());
    }
    if (auto saved = model::saveNativeModel(source->model, out); !saved) {
      return Outcome::failure(saved.error());
    }
    const scene::SkinnedModel& m = source->model;
    fmt::print("wrote {}: {} bones, {} vertices, {} triangles, {} animations ({})\n", out.string(),
               m.skeleton.bones.size(), m.mesh.vertices.size(), m.mesh.indices.size() / 3, m.animations.size(),
               source->label);
    return kExitOk;
  };
}

}  // namespace skinview::app
