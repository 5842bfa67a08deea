// Nodes -> bones: the scene's node trees in parents-first order.
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

glm::vec3 toVec3(const std::vector<double>& v, const std::string& where) {
  if (v.size() != 3) fail(where + ": has " + std::to_string(v.size()) + " numbers; expected 3");
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A node matrix as translation, rotation and scale; a matrix with shear or a
// projective row cannot be animated as TRS and is refused.
anim::Transform decompose(const std::vector<double>& m, const std::string& where) {
  if (m.size() != 16) fail(where + ".matrix: has " + std::to_string(m.size()) + " numbers; expected 16");
  glm::mat4 mat;
  for (int i = 0; i < 16; ++i) glm::value_ptr(mat)[i] = static_cast<float>(m[static_cast<size_t>(i)]);  // column-major, as glTF
  anim::Transform t;
  if (std::optional<std::string> why = anim::decomposeMatrix(mat, t)) fail(where + ".matrix: " + *why);
  return t;
}

anim::Transform nodeTransform(const tinygltf::Node& node, const std::string& where) {
  if (!node.matrix.empty()) {
    if (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty()) {
      fail(where + ": has both a matrix and translation/rotation/scale");
    }
    return decompose(node.matrix, where);
  }
  anim::Transform t;
  if (!node.translation.empty()) t.translation = toVec3(node.translation, where + ".translation");
  if (!node.scale.empty()) t.scale = toVec3(node.scale, where + ".scale");
  if (!node.rotation.empty()) {
    const auto& q = node.rotation;
    if (q.size() != 4) fail(where + ".rotation: has " + std::to_string(q.size()) + " numbers; expected 4");
    // glTF stores x, y, z, w; glm::quat's constructor takes w first.
    t.rotation = glm::quat(static_cast<float>(q[3]), static_cast<float>(q[0]), static_cast<float>(q[1]),
                           static_cast<float>(q[2]));
    const float len = glm::length(t.rotation);
    if (!std::isfinite(len) || len < 1e-6f) fail(where + ".rotation: is not a rotation (length " + std::to_string(len) + ")");
    t.rotation /= len;
  }
  if (!finite(t.translation) || !finite(t.scale)) fail(where + ": has a non-finite translation or scale");
  return t;
}

}  // namespace

uint32_t ImportContext::boneFor(int node, const std::string& where) const {
  if (node < 0 || static_cast<size_t>(node) >= gltf.nodes.size()) {
    fail(where + ": node " + std::to_string(node) + " does not exist (the file has " +
         std::to_string(gltf.nodes.size()) + ")");
  }
  const int32_t bone = boneOfNode[static_cast<size_t>(node)];
  if (bone < 0) fail(where + ": node " + std::to_string(node) + " is not part of the imported scene");
  return static_cast<uint32_t>(bone);
}

void importSkeleton(ImportContext& ctx) {
  const tinygltf::Model& g = ctx.gltf;
  const size_t count = g.nodes.size();
  if (count == 0) fail("the file has no nodes");
  // Parents from the children lists; a node listed twice as a child is not a tree.
  std::vector<int> parent(count, -1);
  for (size_t n = 0; n < count; ++n) {
    for (size_t c = 0; c < g.nodes[n].children.size(); ++c) {
      const int child = g.nodes[n].children[c];
      const std::string where = element("nodes", n) + ".children[" + std::to_string(c) + "]";
      if (child < 0 || static_cast<size_t>(child) >= count) {
        fail(where + ": node " + std::to_string(child) + " does not exist (the file has " + std::to_string(count) + ")");
      }
      if (parent[static_cast<size_t>(child)] != -1 || static_cast<size_t>(child) == n) {
        fail(where + ": node " + std::to_string(child) + " has more than one parent (or is its own)");
      }
      parent[static_cast<size_t>(child)] = static_cast<int>(n);
    }
  }
  // The roots: the default scene's, else scene 0's, else every parentless node.
  std::vector<int> roots;
  if (!g.scenes.empty()) {
    const int sceneIndex = g.defaultScene >= 0 ? g.defaultScene : 0;
    if (static_cast<size_t>(sceneIndex) >= g.scenes.size()) {
      fail("scene " + std::to_string(sceneIndex) + " (the default scene) does not exist");
    }
    const tinygltf::Scene& sc = g.scenes[static_cast<size_t>(sceneIndex)];
    for (size_t i = 0; i < sc.nodes.size(); ++i) {
      const int n = sc.nodes[i];
      const std::string where = element("scenes", static_cast<size_t>(sceneIndex)) + ".nodes[" + std::to_string(i) + "]";
      if (n < 0 || static_cast<size_t>(n) >= count) fail(where + ": node " + std::to_string(n) + " does not exist");
      if (parent[static_cast<size_t>(n)] != -1) fail(where + ": node " + std::to_string(n) + " is not a root");
      roots.push_back(n);
    }
    if (g.scenes.size() > 1) ctx.note("the file has " + std::to_string(g.scenes.size()) + " scenes; scene " +
                                      std::to_string(sceneIndex) + " is imported");
  } else {
    for (size_t n = 0; n < count; ++n) {
      if (parent[n] == -1) roots.push_back(static_cast<int>(n));
    }
  }
  if (roots.empty()) fail("the scene has no nodes");
  // Breadth first from the roots: parents come before children. Nodes in a
  // cycle have a parent but are never reached, so they are simply not in the
  // scene; a cycle reachable from a root is impossible with one parent each.
  ctx.boneOfNode.assign(count, -1);
  std::map<std::string, int> nameUses;
  for (size_t n = 0; n < count; ++n) ++nameUses[g.nodes[n].name.empty() ? "node " + std::to_string(n) : g.nodes[n].name];
  const auto importTrees = [&](const std::vector<int>& from) {
    std::deque<int> queue(from.begin(), from.end());
    while (!queue.empty()) {
      const int n = queue.front();
      queue.pop_front();
      if (ctx.boneOfNode[static_cast<size_t>(n)] != -1) continue;
      const tinygltf::Node& node = g.nodes[static_cast<size_t>(n)];
      checkName(ctx, node.name, element("nodes", static_cast<size_t>(n)));
      anim::RawBone bone;
      bone.name = node.name.empty() ? "node " + std::to_string(n) : node.name;
      if (nameUses[bone.name] > 1) bone.name += " #" + std::to_string(n);
      bone.parent = parent[static_cast<size_t>(n)] < 0 ? -1 : ctx.boneOfNode[static_cast<size_t>(parent[static_cast<size_t>(n)])];
      bone.bind = nodeTransform(node, element("nodes", static_cast<size_t>(n)));
      if (ctx.out.skeleton.bones.size() >= anim::kMaxBones) {
        fail("the scene has more than " + std::to_string(anim::kMaxBones) + " nodes, the bone limit");
      }
      ctx.boneOfNode[static_cast<size_t>(n)] = static_cast<int32_t>(ctx.out.skeleton.bones.size());
      ctx.out.skeleton.bones.push_back(std::move(bone));
      for (int child : node.children) queue.push_back(child);
    }
  };
  importTrees(roots);
  ctx.inScene.assign(count, false);
  for (size_t n = 0; n < count; ++n) ctx.inScene[n] = ctx.boneOfNode[n] >= 0;

  // Joints outside the scene: a skin of a mesh node in the scene may name
  // nodes the scene does not reach (glTF does not forbid it). Their transforms
  // skin the mesh, so their trees become bones too, never drawn.
  std::vector<int> outsideRoots;
  std::set<size_t> skinsReaching;
  for (size_t n = 0; n < count; ++n) {
    const int skin = g.nodes[n].skin;
    if (!ctx.inScene[n] || g.nodes[n].mesh < 0 || skin < 0 || static_cast<size_t>(skin) >= g.skins.size()) continue;
    std::string outside;
    for (const int joint : g.skins[static_cast<size_t>(skin)].joints) {
      if (joint < 0 || static_cast<size_t>(joint) >= count || ctx.boneOfNode[static_cast<size_t>(joint)] >= 0) continue;
      // Up to its root; a node in a cycle never gets there.
      int root = joint;
      for (size_t steps = 0; parent[static_cast<size_t>(root)] != -1; ++steps) {
        if (steps > count) fail(element("nodes", static_cast<size_t>(joint)) + ": is in a cycle of children");
        root = parent[static_cast<size_t>(root)];
      }
      outsideRoots.push_back(root);
      outside += (outside.empty() ? "" : ", ") + std::to_string(joint);
    }
    if (!outside.empty() && skinsReaching.insert(static_cast<size_t>(skin)).second) {
      ctx.note(element("skins", static_cast<size_t>(skin)) + ": joints outside the scene (nodes " + outside +
               ") are imported to skin with, not drawn");
    }
  }
  importTrees(outsideRoots);
}

}  // namespace skinview::model::gltf
