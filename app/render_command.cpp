#include <chrono>
#include <filesystem>
#include <memory>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/option_parsing.hpp"
#include "app/output_path.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/png_io.hpp"
#include "engine/render/offscreen_render.hpp"
#include "app/model_source.hpp"
#include "app/shader_source.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/vs_skin_still.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

struct RenderArgs {
  ModelArguments model;
  std::string anim;   // empty: the first animation
  std::string time = "1.2";
  bool bindPose = false;
  std::string size = "640x480";
  std::string out = "render.png";
  std::string background = "0.11,0.12,0.14";
  float azimuth = 20.0f;
  float elevation = 15.0f;
  std::string skinning = "cpu";
  ShaderArguments shader;
};

// The GPU path: the model skinned by a vs_1_1 shader (ours or --shader),
// lit per vertex by it (docs/gpu-skinning.md). Prints what it used.
Result<image::Rgba8Image> renderGpuSkinned(const gpu::Device& device, const RenderArgs& args,
                                           const scene::SkinnedRuntime& runtime, std::optional<size_t> animation,
                                           float seconds, const render::StillOptions& options) {
  Result<vsskin::SkinningShader> shader = loadShaderArgument(args.shader, runtime);
  if (!shader) return makeError(shader.error());
  Result<vsskin::PreparedMesh> mesh = vsskin::prepareMesh(*shader, runtime);
  if (!mesh) return makeError(mesh.error());
  Result<std::vector<glm::mat4>> palette = scene::samplePalette(runtime, animation, seconds);
  if (!palette) return makeError(palette.error());
  Result<render::VsSkinStillRenderer> renderer =
      render::VsSkinStillRenderer::create(device, options.size, *shader, *mesh, *runtime.materials);
  if (!renderer) return makeError(renderer.error());
  const float aspect = static_cast<float>(options.size.width) / static_cast<float>(options.size.height);
  const render::OrbitCamera camera = render::frameBounds(*options.framing, aspect, options.azimuthDegrees,
                                                         options.elevationDegrees, options.fovYDegrees);
  fmt::print("skinned on the GPU by {} ({} influences, {} batches of at most {} bones in {} constants)\n",
             shader->path.string(), shader->interface.influences, renderer->batchCount(), shader->bonesPerBatch(),
             shader->constantCount);
  return renderer->render(*palette, render::vsSkinSceneConstants(camera, aspect), options.background);
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a model (default: the built-in arm) headlessly to a PNG file");
  addModelArguments(*cmd, args->model);
  CLI::Option* anim = cmd->add_option("--anim", args->anim, "Animation by name or index (default: the first)");
  cmd->add_option("--time", args->time, "Seconds into the animation (past the end: the last pose)")
      ->capture_default_str();
  cmd->add_flag("--bind-pose", args->bindPose, "Render the bind pose instead of an animation")->excludes(anim);
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT, 1 to 8192 each")->capture_default_str();
  cmd->add_option("--out", args->out, "Output PNG path (missing folders are created)")->capture_default_str();
  cmd->add_option("--background", args->background, "Clear colour R,G,B[,A] in [0,1] or #RRGGBB")
      ->capture_default_str();
  cmd->add_option("--azimuth", args->azimuth, "Camera azimuth in degrees about +y")->capture_default_str();
  cmd->add_option("--elevation", args->elevation, "Camera elevation in degrees, -89 to 89")
      ->check(CLI::Range(-89.0f, 89.0f))
      ->capture_default_str();
  cmd->add_option("--skinning", args->skinning,
                  "cpu: the reference skinner, lit per pixel; gpu: a translated vs_1_1 shader, lit per vertex by it "
                  "(--shader and --binding imply gpu)")
      ->check(CLI::IsMember({"cpu", "gpu"}))
      ->capture_default_str();
  addShaderArguments(*cmd, args->shader);
  const CLI::App* command = cmd;

  return [args, &global, command]() -> int {
    Result<ImageSize> size = parseImageSize(args->size, gpu::kMaxOffscreenDimension);
    if (!size) {
      fmt::print(stderr, "skinview render: {}\n", size.error());
      return kExitUsage;
    }
    Result<glm::vec4> background = parseColor(args->background);
    if (!background) {
      fmt::print(stderr, "skinview render: {}\n", background.error());
      return kExitUsage;
    }
    const std::filesystem::path out = args->out;
    if (auto ready = prepareOutput(out); !ready) {
      fmt::print(stderr, "skinview render: {}\n", ready.error());
      return kExitFailure;
    }

    Result<float> seconds = parseSeconds("--time", args->time);
    if (!seconds) {
      fmt::print(stderr, "skinview render: {}\n", seconds.error());
      return kExitUsage;
    }
    Result<ModelSource> source = loadModelArgument(args->model);
    if (source) printImportNotes(*source);
    if (!source) {
      fmt::print(stderr, "skinview render: {}\n", source.error());
      return kExitFailure;
    }
    Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(source->model);
    if (!runtime) {
      fmt::print(stderr, "skinview render: {}: {}\n", source->label, runtime.error());
      return kExitFailure;
    }
    std::optional<size_t> animation;
    if (!args->bindPose && !runtime->animations.empty()) {
      Result<size_t> found = args->anim.empty() ? Result<size_t>(size_t{0}) : findAnimation(*runtime, args->anim);
      if (!found) {
        fmt::print(stderr, "skinview render: {}\n", found.error());
        return kExitUsage;
      }
      animation = *found;
      const float duration = runtime->animations[*found].duration;
      if (*seconds > duration) {
        fmt::print(stderr, "skinview render: warning: --time {:g} is past the end of '{}' ({:g} s); the last pose is shown\n",
                   static_cast<double>(*seconds), runtime->animations[*found].name, static_cast<double>(duration));
      }
    } else if (!args->anim.empty()) {
      fmt::print(stderr, "skinview render: {} has no animations\n", source->label);
      return kExitUsage;
    }
    // CPU reference skinning until the GPU path lands; framed on the whole animation.
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, animation, *seconds);
    Result<scene::Bounds> framing = scene::animationBounds(*runtime, animation);
    if (!posed || !framing) {
      fmt::print(stderr, "skinview render: {}\n", !posed ? posed.error() : framing.error());
      return kExitFailure;
    }

    const auto start = std::chrono::steady_clock::now();
    std::optional<gpu::GpuContext> gpuContext = openGpu(global);
    if (!gpuContext) return kExitFailure;
    const gpu::Device& device = gpuContext->device;

    render::StillOptions options;
    options.size = {size->width, size->height};
    options.background = *background;
    options.azimuthDegrees = args->azimuth;
    options.elevationDegrees = args->elevation;
    options.framing = *framing;
    const auto renderStart = std::chrono::steady_clock::now();
    const bool gpuSkinning = args->skinning == "gpu" || command->count("--shader") || command->count("--binding");
    Result<image::Rgba8Image> picture =
        gpuSkinning ? renderGpuSkinned(device, *args, *runtime, animation, *seconds, options)
                    : render::renderStill(device, scene::toStaticMesh(*runtime, *posed), options);
    if (!picture) {
      fmt::print(stderr, "skinview render: {}\n", picture.error());
      return finish(gpuContext->instance, kExitFailure);
    }
    const auto renderEnd = std::chrono::steady_clock::now();
    if (auto written = image::writePng(out, *picture, render::rendererMetadata(device)); !written) {
      fmt::print(stderr, "skinview render: {}\n", written.error());
      return finish(gpuContext->instance, kExitFailure);
    }
    const auto end = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    fmt::print("wrote {} ({}x{}, {}, {}) on {}: set-up {:.0f} ms, render {:.0f} ms, total {:.0f} ms\n", out.string(),
               size->width, size->height, source->label,
               animation ? fmt::format("'{}' at {:g} s", runtime->animations[*animation].name, static_cast<double>(*seconds))
                         : std::string("bind pose"),
               device.info().name, ms(start, renderStart), ms(renderStart, renderEnd),
               ms(start, end));
    return finish(gpuContext->instance, kExitOk);
  };
}

}  // namespace skinview::app
