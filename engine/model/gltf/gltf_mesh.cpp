// Mesh nodes -> one SkinnedMesh: vertices, triangle lists, submeshes and the
// palette entries the vertices are skinned by. See gltf_loader.hpp for the
// placement rules (skinned vertices in skin space, rigid ones by their node).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "engine/model/gltf/gltf_accessor.hpp"
#include "engine/model/gltf/gltf_compression.hpp"
#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

constexpr double kWeightSumTolerance = 1e-5;  // |sum - 1| beyond this is renormalised

// Palette entries, shared by identical (bone, inverse bind) pairs.
class PaletteBuilder {
 public:
  explicit PaletteBuilder(std::vector<scene::PaletteJoint>& palette) : palette_(palette) {}
  uint16_t entry(uint32_t bone, const glm::mat4& inverseBind) {
    std::array<float, 16> key;
    std::memcpy(key.data(), glm::value_ptr(inverseBind), sizeof(key));
    auto [it, added] = index_.try_emplace({bone, key}, palette_.size());
    if (added) {
      if (palette_.size() >= scene::kMaxPaletteSize) fail("the model needs more than 65536 palette entries");
      palette_.push_back({bone, inverseBind});
    }
    return static_cast<uint16_t>(it->second);
  }

 private:
  std::vector<scene::PaletteJoint>& palette_;
  std::map<std::pair<uint32_t, std::array<float, 16>>, size_t> index_;
};

struct SkinJoints {
  std::vector<uint32_t> bones;
  std::vector<glm::mat4> inverseBind;
};

// What every skin must be, used or not: some joints, no more than bones.
void checkSkinShape(const ImportContext& ctx, size_t s) {
  const tinygltf::Skin& skin = ctx.gltf.skins[s];
  const std::string where = element("skins", s);
  if (skin.joints.empty()) fail(where + ": has no joints");
  if (skin.joints.size() > anim::kMaxBones) {
    fail(where + ".joints: " + std::to_string(skin.joints.size()) + " joints is over the limit of " +
         std::to_string(anim::kMaxBones) + " (the bone limit)");
  }
}

// A skin's joints as bones, with their inverse binds. glTF requires distinct
// joints; each is a bone (a node of the scene, or of a tree imported for it).
SkinJoints readSkin(ImportContext& ctx, size_t s) {
  const tinygltf::Skin& skin = ctx.gltf.skins[s];
  const std::string where = element("skins", s);
  SkinJoints out;
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    out.bones.push_back(ctx.boneFor(skin.joints[j], where + ".joints[" + std::to_string(j) + "]"));
  }
  if (skin.skeleton >= 0) (void)ctx.boneFor(skin.skeleton, where + ".skeleton");
  out.inverseBind.assign(skin.joints.size(), glm::mat4(1.0f));  // glTF: identity when absent
  if (skin.inverseBindMatrices >= 0) {
    FloatArray m = readFloats(ctx, skin.inverseBindMatrices,
                              {where + ".inverseBindMatrices", {TINYGLTF_TYPE_MAT4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}});
    if (m.count < skin.joints.size()) {
      fail(where + ".inverseBindMatrices: " + std::to_string(m.count) + " matrices for " +
           std::to_string(skin.joints.size()) + " joints");
    }
    for (size_t j = 0; j < skin.joints.size(); ++j) std::memcpy(glm::value_ptr(out.inverseBind[j]), &m.values[j * 16], 64);
  }
  return out;
}

// The triangle list of a primitive, every index checked against `vertexCount`.
std::vector<uint32_t> triangleList(ImportContext& ctx, const tinygltf::Primitive& prim, size_t vertexCount,
                                   const std::string& where) {
  std::vector<uint32_t> source;
  if (prim.indices >= 0) {
    source = readUints(ctx, prim.indices,
                       {where + ".indices", {TINYGLTF_TYPE_SCALAR},
                        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}});
    for (size_t i = 0; i < source.size(); ++i) {
      if (source[i] >= vertexCount) {
        fail(where + ".indices: element " + std::to_string(i) + " is " + std::to_string(source[i]) +
             "; the primitive has " + std::to_string(vertexCount) + " vertices");
      }
    }
  } else {
    source.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) source[i] = static_cast<uint32_t>(i);
  }
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  // The list's size, checked against the model's index limit before it is built.
  const size_t listSize = mode == TINYGLTF_MODE_TRIANGLES ? source.size() : source.size() < 3 ? 0 : 3 * (source.size() - 2);
  if (ctx.out.mesh.indices.size() + listSize > ctx.limits.maxIndices) {
    fail(where + ": the model would have more than " + std::to_string(ctx.limits.maxIndices) + " indices, the limit");
  }
  std::vector<uint32_t> list;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (source.size() % 3 != 0) fail(where + ": " + std::to_string(source.size()) + " indices is not a whole number of triangles");
    list = std::move(source);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    list.reserve(listSize);
    for (size_t i = 0; i + 2 < source.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // glTF 2.0, 3.7.2.1: alternate winding
        list.insert(list.end(), {source[i], source[i + 1 + i % 2], source[i + 2 - i % 2]});
      } else {
        list.insert(list.end(), {source[i + 1], source[i + 2], source[0]});
      }
    }
  }
  return list;
}

// Smooth normals: area-weighted face normals summed at shared indices.
std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& triangles) {
  std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const glm::vec3& a = positions[triangles[t]];
    const glm::vec3 n = glm::cross(positions[triangles[t + 1]] - a, positions[triangles[t + 2]] - a);
    for (size_t k = 0; k < 3; ++k) sum[triangles[t + k]] += n;
  }
  return sum;
}

struct InfluenceCounts {
  size_t truncated = 0;     // more than scene::kMaxInfluences influences
  size_t mostInfluences = 0;  // the most a vertex had
  size_t renormalised = 0;  // weight sum not 1, renormalised
  size_t unnormalised = 0;  // weight sum not 1, kept (keepWeights)
  size_t unweighted = 0;    // all weights zero: follows the mesh node
};

// The primitives that had no NORMAL, for one note however many they are.
constexpr size_t kNamedPrimitives = 4;  // named in the note; the rest counted

class MeshImporter {
 public:
  explicit MeshImporter(ImportContext& ctx) : ctx_(ctx), palette_(ctx.out.palette) {
    // Every skin's shape now; its joints when a mesh uses it (skinJoints).
    for (size_t s = 0; s < ctx.gltf.skins.size(); ++s) checkSkinShape(ctx, s);
    skins_.resize(ctx.gltf.skins.size());
  }

  void importNode(size_t nodeIndex) {
    const tinygltf::Node& node = ctx_.gltf.nodes[nodeIndex];
    const std::string nodeName = element("nodes", nodeIndex);
    if (node.mesh < 0) return;
    if (static_cast<size_t>(node.mesh) >= ctx_.gltf.meshes.size()) {
      fail(nodeName + ": mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
           std::to_string(ctx_.gltf.meshes.size()) + ")");
    }
    if (node.skin >= 0 && static_cast<size_t>(node.skin) >= skins_.size()) {
      fail(nodeName + ": skin " + std::to_string(node.skin) + " does not exist (the file has " +
           std::to_string(skins_.size()) + ")");
    }
    const tinygltf::Mesh& mesh = ctx_.gltf.meshes[static_cast<size_t>(node.mesh)];
    // The instance's primitives are appended one after the other: its morph
    // targets cover one range of vertices.
    MorphSetBuilder morph(ctx_, nodeIndex);
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      importPrimitive(nodeIndex, mesh.primitives[p],
                      element("meshes", static_cast<size_t>(node.mesh)) + ".primitives[" + std::to_string(p) + "]", morph);
    }
    morph.finish();
  }

  void reportCounts() {
    if (!smoothed_.empty()) {
      std::string names;
      for (size_t i = 0; i < std::min(smoothed_.size(), kNamedPrimitives); ++i) names += (i ? ", " : "") + smoothed_[i];
      if (smoothed_.size() > kNamedPrimitives) names += " and " + std::to_string(smoothed_.size() - kNamedPrimitives) + " more";
      ctx_.note("smooth normals were computed for " +
                (smoothed_.size() == 1 ? std::string("a primitive") : std::to_string(smoothed_.size()) + " primitives") +
                " without NORMAL (" + names + ")");
    }
    if (counts_.truncated) {
      const std::string limit = std::to_string(scene::kMaxInfluences);
      ctx_.note(std::to_string(counts_.truncated) + " vertices had more than " + limit + " influences (up to " +
                std::to_string(counts_.mostInfluences) + "); the " + limit + " largest were kept" +
                (ctx_.options.keepWeights ? "" : " and renormalised"));
    }
    if (counts_.renormalised) {
      ctx_.note(std::to_string(counts_.renormalised) + " vertices had weights not summing to 1; renormalised");
      ctx_.out.renormalisedVertices += counts_.renormalised;
    }
    if (counts_.unnormalised) {
      ctx_.note(std::to_string(counts_.unnormalised) + " vertices have weights not summing to 1; kept as they are");
    }
    if (counts_.unweighted) {
      ctx_.note(std::to_string(counts_.unweighted) + " skinned vertices have all weights zero; they follow their mesh node");
    }
  }

 private:
  void importPrimitive(size_t nodeIndex, const tinygltf::Primitive& prim, const std::string& where,
                       MorphSetBuilder& morph) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      ctx_.note(where + ": mode " + std::to_string(mode) + " (points or lines) is not drawn; only triangles are");
      return;
    }
    auto attribute = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    const int positionAccessor = attribute("POSITION");
    if (positionAccessor < 0) fail(where + ": has no POSITION attribute");
    // Compressed primitives fill their accessors first (then read as any).
    decodeDracoPrimitive(ctx_, prim, where);
    constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT, kByte = TINYGLTF_COMPONENT_TYPE_BYTE,
                  kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kShort = TINYGLTF_COMPONENT_TYPE_SHORT,
                  kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    // Component types: glTF 2.0 plus KHR_mesh_quantization's additions.
    const FloatArray position =
        readFloats(ctx_, positionAccessor, {where + " POSITION", {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kUByte, kShort, kUShort}});
    const size_t count = position.count;
    // Counted for every primitive read, kept or not, so that primitives that
    // reuse one large accessor cannot make us read it without end.
    readVertices_ += count;
    if (readVertices_ > ctx_.limits.maxVertices) {
      fail(where + ": the model would have more than " + std::to_string(ctx_.limits.maxVertices) +
           " vertices, the limit (counting every triangle primitive's POSITION)");
    }
    auto optional = [&](const char* name, std::initializer_list<int> types, std::initializer_list<int> components) {
      const int a = attribute(name);
      FloatArray values;
      if (a < 0) return values;
      values = readFloats(ctx_, a, {where + " " + name, types, components});
      if (values.count != count) {
        fail(where + " " + name + ": " + std::to_string(values.count) + " elements; POSITION has " + std::to_string(count));
      }
      return values;
    };
    const FloatArray normal = optional("NORMAL", {TINYGLTF_TYPE_VEC3}, {kFloat, kByte, kShort});
    // The texture coordinates are the set the primitive's material samples
    // (scene::Material::texCoordSet); the material index is checked below.
    const uint32_t uvSet = prim.material >= 0 && static_cast<size_t>(prim.material) < ctx_.out.materials.materials.size()
                               ? ctx_.out.materials.materials[static_cast<size_t>(prim.material)].texCoordSet
                               : 0;
    const std::string uvName = "TEXCOORD_" + std::to_string(uvSet);
    if (uvSet != 0 && attribute(uvName.c_str()) < 0) {
      ctx_.note(where + ": its material samples " + uvName + ", which the primitive does not have; its texture "
                "coordinates are 0");
    }
    const FloatArray texcoord = optional(uvName.c_str(), {TINYGLTF_TYPE_VEC2}, {kFloat, kByte, kUByte, kShort, kUShort});
    const FloatArray color = optional("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {kFloat, kUByte, kUShort});
    const std::vector<uint32_t> triangles = triangleList(ctx_, prim, count, where);
    if (triangles.empty()) {
      ctx_.note(where + ": has no triangles and is skipped");
      return;
    }

    std::vector<glm::vec3> positions(count);
    for (size_t v = 0; v < count; ++v) positions[v] = {position.at(v, 0), position.at(v, 1), position.at(v, 2)};
    std::vector<glm::vec3> normals(count, glm::vec3(0.0f));
    if (!normal.values.empty()) {
      for (size_t v = 0; v < count; ++v) normals[v] = {normal.at(v, 0), normal.at(v, 1), normal.at(v, 2)};
    }
    // Missing or zero normals: smooth ones from the triangles; a vertex no
    // triangle uses gets +z so that the runtime's non-zero rule holds.
    std::vector<glm::vec3> smooth;
    size_t replaced = 0;
    for (size_t v = 0; v < count; ++v) {
      if (glm::dot(normals[v], normals[v]) > 1e-20f) {
        normals[v] = glm::normalize(normals[v]);
        continue;
      }
      if (smooth.empty()) smooth = smoothNormals(positions, triangles);
      normals[v] = glm::dot(smooth[v], smooth[v]) > 1e-30f ? glm::normalize(smooth[v]) : glm::vec3(0.0f, 0.0f, 1.0f);
      ++replaced;
    }
    if (normal.values.empty()) {
      smoothed_.push_back(where);  // one note for all (reportCounts)
    } else if (replaced) {
      ctx_.note(where + " NORMAL: " + std::to_string(replaced) + " zero-length normals were replaced by smooth ones");
    }

    const uint32_t nodeBone = ctx_.boneFor(static_cast<int>(nodeIndex), element("nodes", nodeIndex));
    const tinygltf::Node& node = ctx_.gltf.nodes[nodeIndex];
    const bool skinned = node.skin >= 0 && attribute("JOINTS_0") >= 0;
    if (node.skin >= 0 && !skinned) ctx_.note(where + ": its node has a skin but the primitive has no JOINTS_0; it follows the node rigidly");
    // The node's own entry, made only when a vertex follows the node, so that
    // a skinned mesh's palette holds its joints alone.
    std::optional<uint16_t> rigid;
    auto rigidEntry = [&] {
      if (!rigid) rigid = palette_.entry(nodeBone, glm::mat4(1.0f));
      return *rigid;
    };

    // Every JOINTS_n/WEIGHTS_n pair, n = 0, 1, ... as long as the file has them.
    std::vector<std::vector<uint32_t>> jointSets;
    std::vector<FloatArray> weightSets;
    if (skinned) {
      for (size_t set = 0;; ++set) {
        const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
        const int ja = attribute(jn.c_str()), wa = attribute(wn.c_str());
        if (ja < 0 && wa < 0) break;
        if (ja < 0 || wa < 0) fail(where + ": has " + (ja < 0 ? wn : jn) + " without " + (ja < 0 ? jn : wn));
        jointSets.push_back(readUints(ctx_, ja, {where + " " + jn, {TINYGLTF_TYPE_VEC4}, {kUByte, kUShort}}));
        weightSets.push_back(readFloats(ctx_, wa, {where + " " + wn, {TINYGLTF_TYPE_VEC4}, {kFloat, kUByte, kUShort}}));
        if (jointSets.back().size() != count * 4 || weightSets.back().count != count) {
          fail(where + " " + jn + "/" + wn + ": element counts differ from POSITION's " + std::to_string(count));
        }
      }
    }

    // The influences first (the mesh's slots widen to the most a vertex
    // keeps), then the vertices.
    // At most four per set, and kMaxInfluences (skinVertex keeps the largest).
    const size_t cap = std::clamp<size_t>(4 * jointSets.size(), 1, scene::kMaxInfluences);
    std::vector<uint16_t> joints(count * cap, 0);
    std::vector<float> weights(count * cap, 0.0f);
    std::vector<uint32_t> kept(count, 1);
    for (size_t v = 0; v < count; ++v) {
      const std::span<uint16_t> j(joints.data() + v * cap, cap);
      const std::span<float> w(weights.data() + v * cap, cap);
      if (skinned) {
        kept[v] = skinVertex(v, static_cast<size_t>(node.skin), jointSets, weightSets, rigidEntry, j, w, where);
      } else {
        j[0] = rigidEntry();
        w[0] = 1.0f;
      }
    }
    const uint32_t slots = *std::max_element(kept.begin(), kept.end());
    if (slots > ctx_.out.mesh.influences) ctx_.out.mesh.setInfluenceSlots(slots);

    const uint32_t base = static_cast<uint32_t>(ctx_.out.mesh.vertices.size());
    for (size_t v = 0; v < count; ++v) {
      scene::SkinnedVertex out;
      out.position = positions[v];
      out.normal = normals[v];
      if (!texcoord.values.empty()) out.texcoord = {texcoord.at(v, 0), texcoord.at(v, 1)};
      if (!color.values.empty()) {
        out.color = {color.at(v, 0), color.at(v, 1), color.at(v, 2), color.components == 4 ? color.at(v, 3) : 1.0f};
      }
      ctx_.out.mesh.addVertex(out, std::span<const uint16_t>(joints).subspan(v * cap, kept[v]),
                              std::span<const float>(weights).subspan(v * cap, kept[v]));
    }
    scene::Submesh sub;
    sub.firstIndex = static_cast<uint32_t>(ctx_.out.mesh.indices.size());
    sub.indexCount = static_cast<uint32_t>(triangles.size());
    if (prim.material >= 0) {
      if (static_cast<size_t>(prim.material) >= ctx_.out.materials.materials.size()) {
        fail(where + ": material " + std::to_string(prim.material) + " does not exist (the file has " +
             std::to_string(ctx_.out.materials.materials.size()) + ")");
      }
      sub.material = static_cast<uint32_t>(prim.material);
    }
    for (uint32_t i : triangles) ctx_.out.mesh.indices.push_back(base + i);
    ctx_.out.mesh.submeshes.push_back(sub);
    morph.addPrimitive(prim, count, where);
  }

  // Vertex v's influences into `joints` and `weights` (four slots per set,
  // at most kMaxInfluences), largest first; returns how many it keeps.
  uint32_t skinVertex(size_t v, size_t skinIndex, const std::vector<std::vector<uint32_t>>& jointSets,
                      const std::vector<FloatArray>& weightSets, const std::function<uint16_t()>& rigidEntry,
                      std::span<uint16_t> joints, std::span<float> weights, const std::string& where) {
    const SkinJoints& skin = skinJoints(skinIndex);
    std::vector<std::pair<float, uint32_t>>& influences = scratch_;  // weight, joint
    influences.clear();
    for (size_t set = 0; set < jointSets.size(); ++set) {
      for (size_t k = 0; k < 4; ++k) {
        const float w = weightSets[set].at(v, static_cast<uint32_t>(k));
        const uint32_t j = jointSets[set][v * 4 + k];
        if (w < 0.0f) {
          fail(where + " WEIGHTS_" + std::to_string(set) + ": vertex " + std::to_string(v) + " has a negative weight");
        }
        if (w == 0.0f) continue;  // a zero weight's joint is never read
        if (j >= skin.bones.size()) {
          fail(where + " JOINTS_" + std::to_string(set) + ": vertex " + std::to_string(v) + " names joint " +
               std::to_string(j) + "; " + element("skins", skinIndex) + " has " + std::to_string(skin.bones.size()));
        }
        // The same joint twice is one influence.
        auto same = std::find_if(influences.begin(), influences.end(), [&](const auto& i) { return i.second == j; });
        if (same != influences.end()) {
          same->first += w;
        } else {
          influences.emplace_back(w, j);
        }
      }
    }
    if (influences.empty()) {
      ++counts_.unweighted;
      joints[0] = rigidEntry();
      weights[0] = 1.0f;
      return 1;
    }
    std::stable_sort(influences.begin(), influences.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const size_t used = influences.size();
    counts_.mostInfluences = std::max(counts_.mostInfluences, used);
    double sum = 0.0;
    for (size_t i = 0; i < used; ++i) sum += static_cast<double>(influences[i].first);
    const bool offOne = std::abs(sum - 1.0) > kWeightSumTolerance;
    const bool truncated = used > joints.size();
    if (truncated) ++counts_.truncated;
    const size_t kept = std::min<size_t>(used, joints.size());
    double keptSum = 0.0;
    for (size_t i = 0; i < kept; ++i) keptSum += static_cast<double>(influences[i].first);
    const bool renormalise = !ctx_.options.keepWeights && (offOne || truncated);
    if (offOne) ++(ctx_.options.keepWeights ? counts_.unnormalised : counts_.renormalised);
    for (size_t i = 0; i < kept; ++i) {
      const uint32_t j = influences[i].second;
      joints[i] = palette_.entry(skin.bones[j], skin.inverseBind[j]);
      weights[i] = renormalise ? static_cast<float>(static_cast<double>(influences[i].first) / keptSum) : influences[i].first;
    }
    return static_cast<uint32_t>(kept);
  }

  ImportContext& ctx_;
  PaletteBuilder palette_;
  // Read when a mesh node of the scene first uses them: a skin nothing
  // draws is not read (its joints may lie in another scene).
  const SkinJoints& skinJoints(size_t s) {
    if (!skins_[s]) skins_[s] = readSkin(ctx_, s);
    return *skins_[s];
  }
  std::vector<std::optional<SkinJoints>> skins_;
  InfluenceCounts counts_;
  std::vector<std::string> smoothed_;  // primitives without NORMAL, in import order
  size_t readVertices_ = 0;  // POSITION elements of every primitive read so far
  std::vector<std::pair<float, uint32_t>> scratch_;  // skinVertex's influences of one vertex
};

}  // namespace

void importMeshes(ImportContext& ctx) {
  MeshImporter importer(ctx);
  for (size_t n = 0; n < ctx.gltf.nodes.size(); ++n) {
    if (ctx.inScene[n]) importer.importNode(n);
  }
  importer.reportCounts();
  if (ctx.out.mesh.indices.empty()) fail("the scene has no triangles to draw");
}

}  // namespace skinview::model::gltf
