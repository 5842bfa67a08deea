// Animations -> raw tracks, one per animated node (bone), named by the bone.
// Validation of times and values beyond what reading needs is left to
// anim::buildAnimation, which the loader runs through buildSkinnedRuntime.
#include <map>
#include <string>

#include "engine/model/gltf/gltf_accessor.hpp"
#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

anim::Interpolation interpolationOf(const std::string& name, const std::string& where) {
  if (name.empty() || name == "LINEAR") return anim::Interpolation::Linear;
  if (name == "STEP") return anim::Interpolation::Step;
  if (name == "CUBICSPLINE") return anim::Interpolation::CubicSpline;
  fail(where + ": interpolation '" + name + "' is not LINEAR, STEP or CUBICSPLINE");
}

template <typename T>
void fillChannel(anim::Channel<T>& channel, anim::Interpolation interpolation, std::vector<float> times,
                 const FloatArray& values, const std::string& where) {
  const size_t perKey = interpolation == anim::Interpolation::CubicSpline ? 3 : 1;
  if (values.count != times.size() * perKey) {
    fail(where + ": " + std::to_string(values.count) + " output values for " + std::to_string(times.size()) +
         " keys" + (perKey == 3 ? " (CUBICSPLINE needs 3 per key)" : ""));
  }
  channel.interpolation = interpolation;
  channel.times = std::move(times);
  channel.values.resize(values.count);
  for (size_t i = 0; i < values.count; ++i) {
    if constexpr (std::is_same_v<T, glm::quat>) {
      // glTF stores x, y, z, w; glm::quat's constructor takes w first.
      channel.values[i] = glm::quat(values.at(i, 3), values.at(i, 0), values.at(i, 1), values.at(i, 2));
    } else {
      channel.values[i] = glm::vec3(values.at(i, 0), values.at(i, 1), values.at(i, 2));
    }
  }
}

// A "weights" channel: the morph weights of the set of its node's mesh.
void importWeightsChannel(ImportContext& ctx, const tinygltf::Animation& ga, const tinygltf::AnimationChannel& ch,
                          const std::string& cw, anim::RawAnimation& out) {
  if (ch.target_node < 0) {
    ctx.note(cw + " has no target node and is ignored");
    return;
  }
  auto set = ctx.morphSetOfNode.find(ch.target_node);
  if (set == ctx.morphSetOfNode.end()) {
    ctx.note(cw + ": node " + std::to_string(ch.target_node) + " has no morph targets in the scene; its weights channel is ignored");
    return;
  }
  if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= ga.samplers.size()) {
    fail(cw + ": sampler " + std::to_string(ch.sampler) + " does not exist (the animation has " +
         std::to_string(ga.samplers.size()) + ")");
  }
  for (const anim::MorphTrack& t : out.morphTracks) {
    if (t.set == set->second) fail(cw + ": a second weights channel for node " + std::to_string(ch.target_node));
  }
  const tinygltf::AnimationSampler& s = ga.samplers[static_cast<size_t>(ch.sampler)];
  const std::string sw = cw.substr(0, cw.find(".channels")) + ".samplers[" + std::to_string(ch.sampler) + "]";
  anim::MorphTrack track;
  track.set = set->second;
  track.targets = static_cast<uint32_t>(ctx.out.morphs[set->second].targets.size());
  track.interpolation = interpolationOf(s.interpolation, sw);
  if (s.input >= 0 && static_cast<size_t>(s.input) < ctx.gltf.accessors.size()) {
    ctx.animationKeys += ctx.gltf.accessors[static_cast<size_t>(s.input)].count;
    if (ctx.animationKeys > ctx.limits.maxAnimationKeys) {
      fail(sw + ".input: the animations would have more than " + std::to_string(ctx.limits.maxAnimationKeys) +
           " keys in all, the limit");
    }
  }
  FloatArray input = readFloats(ctx, s.input, {sw + ".input", {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}});
  const FloatArray values = readFloats(ctx, s.output,
                                       {sw + ".output",
                                        {TINYGLTF_TYPE_SCALAR},
                                        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}});
  const size_t perKey = size_t{track.targets} * (track.interpolation == anim::Interpolation::CubicSpline ? 3 : 1);
  if (values.count != input.count * perKey) {
    fail(sw + ".output: " + std::to_string(values.count) + " weights for " + std::to_string(input.count) + " keys of " +
         std::to_string(track.targets) + " morph targets (" + std::to_string(perKey) + " per key)");
  }
  track.times = std::move(input.values);
  track.values = values.values;
  out.morphTracks.push_back(std::move(track));
}

}  // namespace

void importAnimations(ImportContext& ctx) {
  const tinygltf::Model& g = ctx.gltf;
  constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT, kByte = TINYGLTF_COMPONENT_TYPE_BYTE,
                kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kShort = TINYGLTF_COMPONENT_TYPE_SHORT,
                kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (g.animations.size() > ctx.limits.maxAnimations) {
    fail("animations: " + std::to_string(g.animations.size()) + " animations is over the limit of " +
         std::to_string(ctx.limits.maxAnimations));
  }
  for (size_t a = 0; a < g.animations.size(); ++a) {
    const tinygltf::Animation& ga = g.animations[a];
    const std::string aw = element("animations", a);
    checkName(ctx, ga.name, aw);
    anim::RawAnimation out;
    out.name = ga.name.empty() ? "animation " + std::to_string(a) : ga.name;
    std::map<uint32_t, size_t> trackOfBone;
    for (size_t c = 0; c < ga.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = ga.channels[c];
      const std::string cw = aw + ".channels[" + std::to_string(c) + "]";
      if (ch.target_path == "weights") {
        importWeightsChannel(ctx, ga, ch, cw, out);
        continue;
      }
      if (ch.target_path != "translation" && ch.target_path != "rotation" && ch.target_path != "scale") {
        fail(cw + ".target.path: '" + ch.target_path + "' is not translation, rotation, scale or weights");
      }
      if (ch.target_node < 0) {  // allowed by glTF when an extension names the target
        ctx.note(cw + " has no target node and is ignored");
        continue;
      }
      const uint32_t bone = ctx.boneFor(ch.target_node, cw + ".target");
      if (ch.sampler < 0 || static_cast<size_t>(ch.sampler) >= ga.samplers.size()) {
        fail(cw + ": sampler " + std::to_string(ch.sampler) + " does not exist (the animation has " +
             std::to_string(ga.samplers.size()) + ")");
      }
      const tinygltf::AnimationSampler& s = ga.samplers[static_cast<size_t>(ch.sampler)];
      const std::string sw = aw + ".samplers[" + std::to_string(ch.sampler) + "]";
      const anim::Interpolation interpolation = interpolationOf(s.interpolation, sw);
      // Keys are capped over the whole file, by the count the input accessor
      // claims, before it is read: many channels may share one sampler.
      if (s.input >= 0 && static_cast<size_t>(s.input) < g.accessors.size()) {
        ctx.animationKeys += g.accessors[static_cast<size_t>(s.input)].count;
        if (ctx.animationKeys > ctx.limits.maxAnimationKeys) {
          fail(sw + ".input: the animations would have more than " + std::to_string(ctx.limits.maxAnimationKeys) +
               " keys in all, the limit");
        }
      }
      FloatArray input = readFloats(ctx, s.input, {sw + ".input", {TINYGLTF_TYPE_SCALAR}, {kFloat}});
      auto [it, added] = trackOfBone.try_emplace(bone, out.tracks.size());
      if (added) {
        out.tracks.emplace_back();
        out.tracks.back().bone = ctx.out.skeleton.bones[bone].name;
      }
      anim::RawTrack& track = out.tracks[it->second];
      if (ch.target_path == "rotation") {
        if (!track.rotation.empty()) fail(cw + ": a second rotation channel for node " + std::to_string(ch.target_node));
        const FloatArray values =
            readFloats(ctx, s.output, {sw + ".output", {TINYGLTF_TYPE_VEC4}, {kFloat, kByte, kUByte, kShort, kUShort}});
        fillChannel(track.rotation, interpolation, std::move(input.values), values, sw);
      } else {
        anim::Channel<glm::vec3>& channel = ch.target_path == "translation" ? track.translation : track.scale;
        if (!channel.empty()) fail(cw + ": a second " + ch.target_path + " channel for node " + std::to_string(ch.target_node));
        const FloatArray values =
            readFloats(ctx, s.output, {sw + ".output", {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kUByte, kShort, kUShort}});
        fillChannel(channel, interpolation, std::move(input.values), values, sw);
      }
    }
    // Kept even when empty, so that animation indices are the file's.
    if (out.tracks.empty() && out.morphTracks.empty()) ctx.note(aw + " '" + out.name + "' animates nothing this importer reads; it holds the bind pose");
    ctx.out.animations.push_back(std::move(out));
  }
}

}  // namespace skinview::model::gltf
