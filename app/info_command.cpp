// skinview info [MODEL]: what a model holds (bones, mesh, influences,
// animations), without touching Vulkan.
#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/json_report.hpp"
#include "app/model_source.hpp"
#include "app/shader_source.hpp"
#include "engine/model/model_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

struct InfoArgs {
  ModelArguments model;
  ShaderArguments shader;
  bool json = false;
};

// Keys of one animation, by channel kind.
struct KeyCounts {
  size_t rotation = 0, translation = 0, scale = 0, morphWeights = 0;
  size_t total() const { return rotation + translation + scale + morphWeights; }
};

KeyCounts keyCounts(const anim::Animation& animation) {
  KeyCounts k;
  for (const anim::Track& t : animation.tracks) {
    k.rotation += t.rotation.keyCount();
    k.translation += t.translation.keyCount();
    k.scale += t.scale.keyCount();
  }
  for (const anim::MorphTrack& t : animation.morphTracks) k.morphWeights += t.times.size();
  return k;
}

// Vertices by their number of influences (non-zero weights): index n holds
// the vertices with n.
std::array<size_t, scene::kMaxInfluences + 1> influenceHistogram(const scene::SkinnedMesh& mesh) {
  std::array<size_t, scene::kMaxInfluences + 1> histogram{};
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    size_t used = 0;
    for (float w : mesh.weightsOf(v)) used += w != 0.0f ? 1u : 0u;
    ++histogram[used];
  }
  return histogram;
}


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
  const std::array<size_t, scene::kMaxInfluences + 1> histogram = influenceHistogram(mesh);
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
    const KeyCounts k = keyCounts(animation);
    fmt::print("  {} {}: duration {:g} s, {} tracks, {} keys (rotation {}, translation {}{}{})\n", a, animation.name,
               static_cast<double>(animation.duration), animation.tracks.size() + animation.morphTracks.size(),
               k.total(), k.rotation, k.translation, k.scale ? fmt::format(", scale {}", k.scale) : std::string(),
               k.morphWeights ? fmt::format(", morph weights {}", k.morphWeights) : std::string());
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
// How the model fits a vs_1_1 shader: what the shader path skins, the
// shader, and its batches (or why the shader cannot take the model).
struct ShaderFit {
  std::optional<VsSkinInfluences> limited;  // the vs_1_1 path's runtime, when it keeps fewer influences
  Result<vsskin::SkinningShader> shader = makeError("not loaded");
  Result<vsskin::PreparedMesh> mesh = makeError("not prepared");  // prepared when the shader loaded
  size_t modelVertices = 0;
};

ShaderFit fitShader(const ShaderArguments& args, const scene::SkinnedRuntime& model) {
  ShaderFit fit;
  fit.limited = limitForVsSkin(model);
  const scene::SkinnedRuntime& runtime = fit.limited ? fit.limited->runtime : model;
  fit.modelVertices = runtime.vertexCount();
  fit.shader = loadShaderArgument(args, runtime);
  if (fit.shader) fit.mesh = vsskin::prepareMesh(*fit.shader, runtime);
  return fit;
}

Outcome printShaderFit(const ShaderArguments& args, const scene::SkinnedRuntime& model) {
  const ShaderFit fit = fitShader(args, model);
  if (fit.limited) fmt::print("vs_1_1 path: {}\n", fit.limited->note);
  if (!fit.shader) return Outcome::failure(fit.shader.error());
  const vsskin::SkinningShader& shader = *fit.shader;
  const vsskin::ShaderInterface& i = shader.interface;
  fmt::print("shader: {} ({} influences, {} indices, palette from c{}, {} registers per bone, {} space)\n",
             shader.path.string(), i.influences, vsskin::indexFormatName(i.indexFormat), i.paletteFirst,
             i.registersPerBone, i.paletteSpace == vsskin::PaletteSpace::World ? "world" : "view");
  fmt::print("constants: {} registers, {} bones per batch\n", shader.constantCount, shader.bonesPerBatch());
  if (!fit.mesh) return Outcome::failure(fit.mesh.error());
  fmt::print("batches: {} ({} vertices after duplication at batch seams, {} in the model)\n",
             fit.mesh->batched.batches.size(), fit.mesh->batched.vertexCount(), fit.modelVertices);
  return kExitOk;
}

// The whole of `info` as JSON (docs/json.md, skinview.info/1).
nlohmann::json infoJson(const ModelSource& source, const scene::SkinnedRuntime& runtime) {
  const scene::SkinnedModel& model = source.model;
  nlohmann::json j = jsonReport("info");
  j["model"] = {{"name", model.name}, {"path", source.path.empty() ? nlohmann::json(nullptr) : nlohmann::json(source.path)},
                {"builtIn", source.path.empty()}};
  nlohmann::json bones = nlohmann::json::array();
  for (size_t b = 0; b < model.skeleton.bones.size(); ++b) {
    const anim::RawBone& bone = model.skeleton.bones[b];
    bones.push_back({{"index", b}, {"name", bone.name},
                     {"parent", bone.parent < 0 ? nlohmann::json(nullptr) : nlohmann::json(bone.parent)},
                     {"length", bone.length}});
  }
  j["bones"] = bones;
  nlohmann::json histogram = nlohmann::json::object();
  const auto counts = influenceHistogram(model.mesh);
  for (size_t n = 0; n < counts.size(); ++n) {
    if (counts[n] != 0) histogram[std::to_string(n)] = counts[n];
  }
  j["mesh"] = {{"vertices", model.mesh.vertices.size()}, {"triangles", model.mesh.indices.size() / 3},
               {"influencesPerVertex", histogram}, {"submeshes", std::max<size_t>(model.mesh.submeshes.size(), 1)}};
  j["palette"] = {{"matrices", runtime.paletteSize()}, {"imported", !model.palette.empty()}};
  const scene::MaterialLibrary& library = model.materials;
  const auto texture = [&](const std::optional<uint32_t>& t) -> nlohmann::json {
    if (!t) return nullptr;
    const scene::Texture& tex = library.textures[*t];
    return {{"index", *t}, {"name", tex.name}, {"width", tex.width}, {"height", tex.height}};
  };
  nlohmann::json materials = nlohmann::json::array();
  for (const scene::Material& m : library.materials) {
    const glm::vec4& f = m.baseColorFactor;
    const glm::vec3& e = m.emissiveFactor;
    materials.push_back({{"name", m.name}, {"baseColorFactor", {f.r, f.g, f.b, f.a}},
                         {"baseColorTexture", texture(m.baseColorTexture)}, {"alphaMode", scene::alphaModeName(m.alphaMode)},
                         {"alphaCutoff", m.alphaCutoff}, {"doubleSided", m.doubleSided}, {"unlit", m.unlit},
                         {"emissiveFactor", {e.r, e.g, e.b}}, {"emissiveTexture", texture(m.emissiveTexture)},
                         {"texCoordSet", m.texCoordSet}});
  }
  j["materials"] = materials;
  nlohmann::json morphs = nlohmann::json::array();
  for (const scene::MorphSet& set : runtime.morphs) {
    nlohmann::json targets = nlohmann::json::array();
    for (size_t t = 0; t < set.targets.size(); ++t) {
      targets.push_back({{"name", set.targets[t].name}, {"defaultWeight", set.weights[t]},
                         {"movesPositions", !set.targets[t].positions.empty()},
                         {"movesNormals", !set.targets[t].normals.empty()}});
    }
    morphs.push_back({{"name", set.name}, {"firstVertex", set.firstVertex}, {"vertexCount", set.vertexCount},
                      {"targets", targets}});
  }
  j["morphSets"] = morphs;
  nlohmann::json animations = nlohmann::json::array();
  for (const anim::Animation& a : runtime.animations) {
    const KeyCounts k = keyCounts(a);
    nlohmann::json weights = nlohmann::json::array();
    for (const anim::MorphTrack& t : a.morphTracks) {
      weights.push_back({{"set", t.set}, {"keys", t.times.size()}, {"interpolation", anim::interpolationName(t.interpolation)}});
    }
    animations.push_back({{"name", a.name}, {"duration", a.duration}, {"tracks", a.tracks.size() + a.morphTracks.size()},
                          {"keys", {{"rotation", k.rotation}, {"translation", k.translation}, {"scale", k.scale},
                                    {"morphWeights", k.morphWeights}, {"total", k.total()}}},
                          {"morphWeightTracks", weights}});
  }
  j["animations"] = animations;
  j["importNotes"] = model.importNotes;
  return j;
}

// --shader with --json: the fit, added to the report.
Outcome addShaderFit(nlohmann::json& report, const ShaderArguments& args, const scene::SkinnedRuntime& model) {
  const ShaderFit fit = fitShader(args, model);
  if (!fit.shader) return Outcome::failure(fit.shader.error());
  if (!fit.mesh) return Outcome::failure(fit.mesh.error());
  const vsskin::SkinningShader& shader = *fit.shader;
  const vsskin::ShaderInterface& i = shader.interface;
  report["shader"] = {{"path", shader.path.string()},
                      {"influences", i.influences},
                      {"indexFormat", vsskin::indexFormatName(i.indexFormat)},
                      {"paletteFirst", i.paletteFirst},
                      {"registersPerBone", i.registersPerBone},
                      {"paletteSpace", i.paletteSpace == vsskin::PaletteSpace::World ? "world" : "view"},
                      {"constants", shader.constantCount},
                      {"bonesPerBatch", shader.bonesPerBatch()},
                      {"batches", fit.mesh->batched.batches.size()},
                      {"batchedVertices", fit.mesh->batched.vertexCount()},
                      {"influenceNote", fit.limited ? nlohmann::json(fit.limited->note) : nlohmann::json(nullptr)}};
  return kExitOk;
}

}  // namespace

CommandRunner addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Describe a model: bone tree, mesh counts, influences, animations");
  addModelArguments(*cmd, args->model);
  addShaderArguments(*cmd, args->shader);
  cmd->add_flag("--json", args->json, "Print the report as JSON on standard output (docs/json.md) instead of text");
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
    const bool shaderFit = command->count("--shader") || command->count("--binding") || command->count("--constants");
    if (args->json) {
      nlohmann::json report = infoJson(*source, *runtime);
      if (shaderFit) {
        if (Outcome fit = addShaderFit(report, args->shader, *runtime); !fit.ok()) return fit;
      }
      printJson(report);
      return kExitOk;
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
    if (shaderFit) {
      return printShaderFit(args->shader, *runtime);
    }
    return kExitOk;
  };
}

}  // namespace skinview::app
