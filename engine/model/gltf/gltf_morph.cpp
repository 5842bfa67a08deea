// Morph targets of mesh instances -> scene::MorphSet (see gltf_context.hpp).
#include <string>

#include "engine/model/gltf/gltf_accessor.hpp"
#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

// Zero deltas count against the decode budget like read ones: a file must not
// make us fill more than it could make us read.
void chargeZeros(ImportContext& ctx, size_t components, const std::string& where) {
  ctx.decodedComponents += components;
  if (ctx.decodedComponents > ctx.limits.maxDecodedComponents) {
    fail(where + ": the morph targets would take more than " + std::to_string(ctx.limits.maxDecodedComponents) +
         " components, the limit");
  }
}

}  // namespace

MorphSetBuilder::MorphSetBuilder(ImportContext& ctx, size_t nodeIndex) : ctx_(ctx), node_(nodeIndex) {
  const tinygltf::Node& node = ctx.gltf.nodes[nodeIndex];
  const tinygltf::Mesh& mesh = ctx.gltf.meshes[static_cast<size_t>(node.mesh)];
  const std::string meshName = element("meshes", static_cast<size_t>(node.mesh));
  for (const tinygltf::Primitive& p : mesh.primitives) targetCount_ = std::max(targetCount_, p.targets.size());
  if (targetCount_ == 0) {
    if (!node.weights.empty() || !mesh.weights.empty()) {
      ctx.note(element("nodes", nodeIndex) + ": morph weights for a mesh without morph targets are ignored");
    }
    return;
  }
  if (targetCount_ > scene::kMaxMorphTargets) {
    fail(meshName + ": " + std::to_string(targetCount_) + " morph targets is over the limit of " +
         std::to_string(scene::kMaxMorphTargets));
  }
  set_.name = node.name.empty() ? element("nodes", nodeIndex) : node.name;
  set_.firstVertex = static_cast<uint32_t>(ctx.out.mesh.vertices.size());
  set_.targets.resize(targetCount_);
  hasPositions_.assign(targetCount_, false);
  hasNormals_.assign(targetCount_, false);
  const tinygltf::Value& names = mesh.extras.IsObject() && mesh.extras.Has("targetNames") ? mesh.extras.Get("targetNames")
                                                                                           : tinygltf::Value();
  for (size_t t = 0; t < targetCount_; ++t) {
    const bool named = names.IsArray() && t < names.ArrayLen() && names.Get(static_cast<int>(t)).IsString();
    set_.targets[t].name = named ? names.Get(static_cast<int>(t)).Get<std::string>() : "target " + std::to_string(t);
    checkName(ctx, set_.targets[t].name, meshName + ".extras.targetNames[" + std::to_string(t) + "]");
  }
  // Default weights: the node's, else the mesh's, else 0 (glTF 2.0, 3.7.2.2).
  const bool fromNode = !node.weights.empty();
  const std::vector<double>& weights = fromNode ? node.weights : mesh.weights;
  const std::string weightsWhere = (fromNode ? element("nodes", nodeIndex) : meshName) + ".weights";
  if (!weights.empty() && weights.size() != targetCount_) {
    fail(weightsWhere + ": " + std::to_string(weights.size()) + " weights for " + std::to_string(targetCount_) +
         " morph targets");
  }
  set_.weights.assign(targetCount_, 0.0f);
  for (size_t t = 0; t < weights.size(); ++t) {
    if (!std::isfinite(weights[t])) fail(weightsWhere + "[" + std::to_string(t) + "]: the weight is not a finite number");
    set_.weights[t] = static_cast<float>(weights[t]);
  }
}

void MorphSetBuilder::addPrimitive(const tinygltf::Primitive& prim, size_t vertexCount, const std::string& where) {
  if (targetCount_ == 0) return;
  if (prim.targets.size() != targetCount_) {
    fail(where + ".targets: " + std::to_string(prim.targets.size()) + " morph targets; the mesh's other primitives have " +
         std::to_string(targetCount_) + " (every primitive must have the same)");
  }
  constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT, kByte = TINYGLTF_COMPONENT_TYPE_BYTE,
                kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
  for (size_t t = 0; t < targetCount_; ++t) {
    const std::string tw = where + ".targets[" + std::to_string(t) + "]";
    scene::MorphTarget& target = set_.targets[t];
    for (const auto& [attribute, accessor] : prim.targets[t]) {
      if (attribute == "TANGENT") {
        ctx_.note("TANGENT morph deltas are not used: skinview draws no normal maps (" + tw + ")");
      } else if (attribute != "POSITION" && attribute != "NORMAL") {
        ctx_.note(tw + ": morph deltas of " + attribute + " are ignored; only POSITION and NORMAL move a vertex");
      }
    }
    for (const char* attribute : {"POSITION", "NORMAL"}) {
      const bool position = attribute[0] == 'P';
      std::vector<glm::vec3>& deltas = position ? target.positions : target.normals;
      deltas.resize(set_.vertexCount, glm::vec3(0.0f));  // earlier primitives without this attribute
      auto it = prim.targets[t].find(attribute);
      if (it == prim.targets[t].end()) {
        chargeZeros(ctx_, 3 * vertexCount, tw);
        deltas.resize(set_.vertexCount + vertexCount, glm::vec3(0.0f));
        continue;
      }
      const FloatArray d = readFloats(ctx_, it->second, {tw + " " + attribute, {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kShort}});
      if (d.count != vertexCount) {
        fail(tw + " " + attribute + ": " + std::to_string(d.count) + " deltas; the primitive has " +
             std::to_string(vertexCount) + " vertices");
      }
      for (size_t v = 0; v < vertexCount; ++v) {
        const glm::vec3 delta(d.at(v, 0), d.at(v, 1), d.at(v, 2));
        if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.z)) {
          fail(tw + " " + attribute + ": the delta of vertex " + std::to_string(v) + " is not a finite number");
        }
        deltas.push_back(delta);
      }
      (position ? hasPositions_ : hasNormals_)[t] = true;
    }
  }
  set_.vertexCount += static_cast<uint32_t>(vertexCount);
}

void MorphSetBuilder::finish() {
  if (targetCount_ == 0 || set_.vertexCount == 0) return;
  for (size_t t = 0; t < targetCount_; ++t) {
    if (!hasPositions_[t]) set_.targets[t].positions.clear();
    if (!hasNormals_[t]) set_.targets[t].normals.clear();
  }
  ctx_.morphSetOfNode[static_cast<int>(node_)] = static_cast<uint32_t>(ctx_.out.morphs.size());
  ctx_.out.morphs.push_back(std::move(set_));
}

}  // namespace skinview::model::gltf
