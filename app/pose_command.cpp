// skinview pose [MODEL] [--anim NAME|INDEX] (--time T | --bind-pose) --out FILE.obj:
// the mesh skinned on the CPU by the reference skinner, written as Wavefront
// OBJ, one OBJ vertex per model vertex in model order.
#include <charconv>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/option_parsing.hpp"
#include "app/output_path.hpp"
#include "engine/model/model_loader.hpp"
#include "engine/model/obj_writer.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

struct PoseArgs {
  ModelArguments model;
  std::string anim;   // empty: the first animation
  std::optional<float> time;  // seconds; none: not given
  bool bindPose = false;
  std::string out;
};

}  // namespace

CommandRunner addPoseCommand(CLI::App& app) {
  auto args = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand("pose", "Write the mesh posed at a time (CPU reference skinning) as OBJ");
  addModelArguments(*cmd, args->model);
  CLI::Option* anim = cmd->add_option("--anim", args->anim, "Animation by name or index (default: the first)");
  CLI::Option* time =
      addParsedOption(*cmd, "--time", args->time, [](const std::string& t) { return parseSeconds("--time", t); },
                      "Seconds into the animation, >= 0 (past the end: the last pose, with a warning)")
          ->type_name("SECONDS");
  cmd->add_flag("--bind-pose", args->bindPose, "Write the bind pose instead of an animation")
      ->excludes(anim)
      ->excludes(time);
  cmd->add_option("--out", args->out, "Output .obj path (missing folders are created)")->required();

  return [args]() -> Outcome {
    std::optional<float> seconds = args->time;
    if (!seconds && !args->bindPose) {
      return Outcome::usage("give --time SECONDS (with --anim to choose) or --bind-pose");
    }

    Result<ModelSource> source = loadModelArgument(args->model);
    if (source) printImportNotes(*source);
    if (!source) {
      return Outcome::failure(source.error());
    }
    Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(source->model);
    if (!runtime) {
      return Outcome::failure(fmt::format("{}: {}", source->label, runtime.error()));
    }

    std::optional<size_t> animation;
    std::string what = "the bind pose";
    if (!args->bindPose) {
      if (runtime->animations.empty()) {
        return Outcome::usage(fmt::format("{} has no animations; use --bind-pose", source->label));
      }
      Result<size_t> found = args->anim.empty() ? Result<size_t>(size_t{0}) : findAnimation(*runtime, args->anim);
      if (!found) {
        return Outcome::usage(found.error());
      }
      animation = *found;
      const anim::Animation& a = runtime->animations[*found];
      if (*seconds > a.duration) {
        printWarning(fmt::format("--time {} is past the end of '{}' ({:g} s); writing the pose at {:g} s", *args->time, a.name, static_cast<double>(a.duration), static_cast<double>(a.duration)));
        seconds = a.duration;
      }
      what = fmt::format("animation {} '{}' at {:g} s", *found, a.name, static_cast<double>(*seconds));
    }

    const std::filesystem::path out = args->out;
    if (auto ready = prepareOutput(out); !ready) {
      return Outcome::failure(ready.error());
    }
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, animation, seconds.value_or(0.0f));
    if (!posed) {
      return Outcome::failure(fmt::format("{}: {}", source->label, posed.error()));
    }
    model::ObjMeshView mesh;
    mesh.positions = posed->positions;
    mesh.normals = posed->normals;
    mesh.texcoords = runtime->texcoords;
    mesh.indices = runtime->indices;
    const std::string comment =
        fmt::format("skinview pose: {}, {}\none OBJ vertex per model vertex, in model order", source->label, what);
    if (auto written = model::writeObj(out, mesh, comment); !written) {
      return Outcome::failure(written.error());
    }
    fmt::print("wrote {}: {} vertices, {} triangles ({}, {})\n", out.string(), mesh.positions.size(),
               mesh.indices.size() / 3, source->label, what);
    return kExitOk;
  };
}

}  // namespace skinview::app
