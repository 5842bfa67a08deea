// skinview info [MODEL]: what a model holds (bones, mesh, influences,
// animations), without touching Vulkan.
#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/shader_source.hpp"
#include "engine/model/model_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

struct InfoArgs {
  ModelArguments model;
  ShaderArguments shader;
};

// The bone tree, depth first from each root, children in index order,
// indented two spaces per level.
void printBones(const anim::RawSkeleton& skeleton) {
  const size_t count = skeleton.bones.size();
  std::vector<std::vector<size_t>> children(count);
  std::vector<size_t> roots;
  for (size_t i = 0; i < count; ++i) {
    const int32_t parent = skeleton.bones[i].parent;
    if (parent < 0) {
      roots.push_back(i);
    } else {
      children[static_cast<size_t>(parent)].push_back(i);
    }
  }
  fmt::print("bones: {}\n", count);
  // An explicit stack: a validated skeleton has no cycles, and depth is
  // bounded by the bone count, but recursion depth should not depend on input.
  std::vector<std::pair<size_t, size_t>> stack;  // bone, depth
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, 1);
  while (!stack.empty()) {
    const auto [bone, depth] = stack.back();
    stack.pop_back();
    const anim::RawBone& b = skeleton.bones[bone];
    fmt::print("{:{}}{} (bone {}, length {:g})\n", "", depth * 2, b.name, bone, static_cast<double>(b.length));
    for (auto c = children[bone].rbegin(); c != children[bone].rend(); ++c) stack.emplace_back(*c, depth + 1);
  }
}

void printMesh(const scene::SkinnedMesh& mesh) {
  fmt::print("vertices: {}\n", mesh.vertices.size());
  fmt::print("triangles: {}\n", mesh.indices.size() / 3);
  // Influences = slots with a non-zero weight; 0 is listed only when present.
  std::array<size_t, scene::kMaxInfluences + 1> histogram{};
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    size_t used = 0;
    for (float w : mesh.weightsOf(v)) used += w != 0.0f ? 1u : 0u;
    ++histogram[used];
  }
  std::string line;
  size_t last = histogram.size() - 1;
  while (last > 1 && histogram[last] == 0) --last;
  for (size_t n = histogram[0] ? 0 : 1; n <= last; ++n) {
    line += fmt::format("{}{}: {}", line.empty() ? "" : ", ", n, histogram[n]);
  }
  fmt::print("influences per vertex: {}\n", line);
}

void printAnimations(const scene::SkinnedRuntime& runtime) {
  fmt::print("animations: {}\n", runtime.animations.size());
  for (size_t a = 0; a < runtime.animations.size(); ++a) {
    const anim::Animation& animation = runtime.animations[a];
    size_t rotationKeys = 0, translationKeys = 0, scaleKeys = 0;
    for (const anim::Track& t : animation.tracks) {
      rotationKeys += t.rotation.keyCount();
      translationKeys += t.translation.keyCount();
      scaleKeys += t.scale.keyCount();
    }
    size_t morphKeys = 0;
    for (const anim::MorphTrack& t : animation.morphTracks) morphKeys += t.times.size();
    fmt::print("  {} {}: duration {:g} s, {} tracks, {} keys (rotation {}, translation {}{}{})\n", a, animation.name,
               static_cast<double>(animation.duration), animation.tracks.size() + animation.morphTracks.size(),
               rotationKeys + translationKeys + scaleKeys + morphKeys, rotationKeys, translationKeys,
               scaleKeys ? fmt::format(", scale {}", scaleKeys) : std::string(),
               morphKeys ? fmt::format(", morph weights {}", morphKeys) : std::string());
    for (const anim::MorphTrack& t : animation.morphTracks) {
      fmt::print("    weights of morph set {} '{}': {} keys, {}\n", t.set, runtime.morphs[t.set].name, t.times.size(),
                 anim::interpolationName(t.interpolation));
    }
  }
}

// Morph targets: each set (mesh instance), its range of vertices, its
// targets with their default weights and what they move.
void printMorphs(const scene::SkinnedRuntime& runtime) {
  if (!runtime.morphed()) return;
  fmt::print("morph targets: {} in {} set{}\n", runtime.morphWeightCount(), runtime.morphs.size(),
             runtime.morphs.size() == 1 ? "" : "s");
  for (size_t s = 0; s < runtime.morphs.size(); ++s) {
    const scene::MorphSet& set = runtime.morphs[s];
    fmt::print("  set {} '{}': vertices {} to {}, {} targets\n", s, set.name, set.firstVertex,
               set.firstVertex + set.vertexCount - 1, set.targets.size());
    for (size_t t = 0; t < set.targets.size(); ++t) {
      const scene::MorphTarget& target = set.targets[t];
      const char* moves = !target.positions.empty() && !target.normals.empty() ? "positions and normals"
                          : !target.positions.empty()                          ? "positions"
                          : !target.normals.empty()                            ? "normals"
                                                                               : "nothing";
      fmt::print("    {} '{}': default weight {:g}, moves {}\n", t, target.name, static_cast<double>(set.weights[t]),
                 moves);
    }
  }
}

// The palette, draw ranges, materials and textures (imported models).
void printDrawData(const scene::SkinnedModel& model, const scene::SkinnedRuntime& runtime) {
  fmt::print("palette: {} matrices{}\n", runtime.paletteSize(),
             model.palette.empty() ? " (one per bone)" : " (imported: skin joints, and mesh nodes that move rigidly)");
  const scene::MaterialLibrary& library = model.materials;
  fmt::print("submeshes: {}\n", std::max<size_t>(model.mesh.submeshes.size(), 1));
  fmt::print("materials: {}\n", library.materials.size());
  for (size_t m = 0; m < library.materials.size(); ++m) {
    const scene::Material& material = library.materials[m];
    const glm::vec4& f = material.baseColorFactor;
    std::string texture = "no texture";
    if (material.baseColorTexture) {
      const scene::Texture& t = library.textures[*material.baseColorTexture];
      texture = fmt::format("texture {} '{}' {}x{}", *material.baseColorTexture, t.name, t.width, t.height);
    }
    std::string modes;
    if (material.alphaMode == scene::AlphaMode::Mask) {
      modes += fmt::format(", alpha MASK (cutoff {:g})", static_cast<double>(material.alphaCutoff));
    } else if (material.alphaMode == scene::AlphaMode::Blend) {
      modes += ", alpha BLEND";
    }
    if (material.doubleSided) modes += ", double-sided";
    if (material.unlit) modes += ", unlit";
    const glm::vec3& e = material.emissiveFactor;
    if (e != glm::vec3(0.0f)) {
      modes += fmt::format(", emissive ({:g}, {:g}, {:g})", static_cast<double>(e.r), static_cast<double>(e.g),
                           static_cast<double>(e.b));
      if (material.emissiveTexture) {
        const scene::Texture& t = library.textures[*material.emissiveTexture];
        modes += fmt::format(" x texture {} '{}'", *material.emissiveTexture, t.name);
      }
    }
    if (material.texCoordSet != 0) modes += fmt::format(", TEXCOORD_{}", material.texCoordSet);
    fmt::print("  {} {}: base colour ({:g}, {:g}, {:g}, {:g}), {}{}\n", m, material.name, static_cast<double>(f.r),
               static_cast<double>(f.g), static_cast<double>(f.b), static_cast<double>(f.a), texture, modes);
  }
}

// How the model fits a vs_1_1 shader's constant budget.
Outcome printShaderFit(const ShaderArguments& args, const scene::SkinnedRuntime& model) {
  const std::optional<VsSkinInfluences> limited = limitForVsSkin(model);
  if (limited) fmt::print("vs_1_1 path: {}\n", limited->note);
  const scene::SkinnedRuntime& runtime = limited ? limited->runtime : model;
  Result<vsskin::SkinningShader> shader = loadShaderArgument(args, runtime);
  if (!shader) {
    return Outcome::failure(shader.error());
  }
  const vsskin::ShaderInterface& i = shader->interface;
  fmt::print("shader: {} ({} influences, {} indices, palette from c{}, {} registers per bone, {} space)\n",
             shader->path.string(), i.influences, vsskin::indexFormatName(i.indexFormat), i.paletteFirst,
             i.registersPerBone, i.paletteSpace == vsskin::PaletteSpace::World ? "world" : "view");
  fmt::print("constants: {} registers, {} bones per batch\n", shader->constantCount, shader->bonesPerBatch());
  Result<vsskin::PreparedMesh> mesh = vsskin::prepareMesh(*shader, runtime);
  if (!mesh) {
    return Outcome::failure(mesh.error());
  }
  fmt::print("batches: {} ({} vertices after duplication at batch seams, {} in the model)\n",
             mesh->batched.batches.size(), mesh->batched.vertexCount(), runtime.vertexCount());
  return kExitOk;
}

}  // namespace

CommandRunner addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a model: bone tree, mesh counts, influences, animations");
  addModelArguments(*cmd, args->model);
  addShaderArguments(*cmd, args->shader);
  const CLI::App* command = cmd;

  return [args, command]() -> Outcome {
    Result<ModelSource> source = loadModelArgument(args->model);
    if (!source) {
      return Outcome::failure(source.error());
    }
    // Loaders validate already; the built-in arm is validated here too, and
    // the runtime gives the effective durations.
    Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(source->model);
    if (!runtime) {
      return Outcome::failure(fmt::format("{}: {}", source->label, runtime.error()));
    }
    const scene::SkinnedModel& model = source->model;
    fmt::print("model: {}{}\n", model.name.empty() ? "(unnamed)" : model.name,
               source->path.empty() ? " (built in)" : " (" + source->path + ")");
    printBones(model.skeleton);
    printMesh(model.mesh);
    printDrawData(model, *runtime);
    printMorphs(*runtime);
    printAnimations(*runtime);
    if (!model.importNotes.empty()) {
      fmt::print("import notes: {}\n", model.importNotes.size());
      for (const std::string& note : model.importNotes) fmt::print("  {}\n", note);
      if (model.renormalisedVertices > 0) fmt::print("  ({})\n", kKeepWeightsHint);
    }
    if (command->count("--shader") || command->count("--binding") || command->count("--constants")) {
      return printShaderFit(args->shader, *runtime);
    }
    return kExitOk;
  };
}

}  // namespace skinview::app
