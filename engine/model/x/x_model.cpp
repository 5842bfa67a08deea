// The model layer of the .x importer (engine/model/x_loader.hpp): data
// objects (x_document.hpp) to a SkinnedModel.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <sstream>

#include "engine/anim/transform.hpp"
#include "engine/model/x/x_conventions.hpp"
#include "engine/model/x/x_texture.hpp"
#include "engine/model/x_loader.hpp"
#include "engine/util/text_file.hpp"

namespace skinview::model {
namespace {

using x::XObject;
using x::XReader;
using x::label;

// D3DX's ticks per second when a file has no AnimTicksPerSecond
// (docs/x-import.md: what D3DXLoadMeshHierarchyFromX assumes).
constexpr double kDefaultTicksPerSecond = 4800.0;
constexpr uint32_t kMaxFaceCorners = 64;
constexpr uint64_t kMaxMeshVertices = 1u << 24;
constexpr uint64_t kMaxMeshFaces = 1u << 24;

bool typeIs(const XObject& o, std::string_view type) {
  if (o.type.size() != type.size()) return false;
  for (size_t i = 0; i < type.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(o.type[i])) != std::tolower(static_cast<unsigned char>(type[i]))) return false;
  }
  return true;
}

// A vertex's influences, before the policy of gltf-import.md keeps them.
using Influences = std::vector<std::pair<float, uint16_t>>;  // (weight, palette entry)

class Importer {
 public:
  Importer(std::string file, std::filesystem::path folder, const XLoadOptions& options)
      : file_(std::move(file)), folder_(std::move(folder)), options_(options) {}

  Result<scene::SkinnedModel> run(const x::XDocument& doc) {
    model_.name = file_;
    try {
      for (const XObject& o : doc.objects) {
        if (typeIs(o, "AnimTicksPerSecond")) {
          XReader r(o, file_);
          ticksPerSecond_ = check(r.number("AnimTicksPerSecond"));
          if (ticksPerSecond_ <= 0) fail(r.where() + "ticks per second must be positive");
        } else if (typeIs(o, "Material") && !o.name.empty()) {
          namedMaterials_[o.name] = &o;
        }
      }
      // Frames first (bones), then meshes and animations that refer to them.
      for (const XObject& o : doc.objects) {
        if (typeIs(o, "Frame")) frame(o, -1);
      }
      for (const XObject& o : doc.objects) {
        if (typeIs(o, "Mesh")) mesh(o, rootBone());
      }
      for (const auto& [m, bone] : frameMeshes_) mesh(*m, bone);
      for (const XObject& o : doc.objects) {
        if (typeIs(o, "AnimationSet")) animationSet(o);
      }
      // A file may hold animations outside any set: they form one.
      std::vector<const XObject*> loose;
      for (const XObject& o : doc.objects) {
        if (typeIs(o, "Animation")) loose.push_back(&o);
      }
      if (!loose.empty()) animations(loose, "Animation");
      for (const XObject& o : doc.objects) {
        if (!typeIs(o, "Frame") && !typeIs(o, "Mesh") && !typeIs(o, "AnimationSet") && !typeIs(o, "Animation") &&
            !typeIs(o, "AnimTicksPerSecond") && !typeIs(o, "Material") && !typeIs(o, "Header")) {
          unknown_.insert(o.type);
        }
      }
    } catch (const Error& e) {
      return e;
    }
    if (model_.mesh.vertices.empty()) return makeError(file_ + ": the file has no mesh with vertices");
    notes();
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) { throw makeError(message); }
  template <typename T>
  T check(Result<T> r) {
    if (!r) throw r.failure();
    return std::move(r).value();
  }

  // --- Frames -------------------------------------------------------------

  uint32_t addBone(std::string name, int32_t parent, const anim::Transform& bind) {
    if (model_.skeleton.bones.size() >= anim::kMaxBones) {
      fail(file_ + ": more than " + std::to_string(anim::kMaxBones) + " frames, the bone limit");
    }
    if (name.empty()) name = "frame " + std::to_string(model_.skeleton.bones.size());
    std::string unique = name;
    for (int n = 2; boneByName_.count(unique); ++n) unique = name + " #" + std::to_string(n);
    const auto index = static_cast<uint32_t>(model_.skeleton.bones.size());
    boneByName_.emplace(name, index);  // the first of a name is what references find
    boneByName_.emplace(unique, index);
    anim::RawBone b;
    b.name = unique;
    b.parent = parent;
    b.bind = bind;
    model_.skeleton.bones.push_back(b);
    return index;
  }

  // The bone meshes outside any frame follow: made on first use.
  uint32_t rootBone() {
    if (!root_) root_ = addBone("(model)", -1, anim::Transform{});
    return *root_;
  }

  glm::mat4 readMatrix(XReader& r, const char* member) {
    double m[16];
    for (double& v : m) v = check(r.number(member));
    return x::matrixFromX(m);
  }

  anim::Transform decompose(const glm::mat4& m, const std::string& where) {
    anim::Transform t;
    if (std::optional<std::string> why = anim::decomposeMatrix(m, t)) fail(where + "the matrix " + *why);
    return t;
  }

  void frame(const XObject& o, int32_t parent) {
    anim::Transform bind;
    for (const XObject& c : o.children) {
      if (typeIs(c, "FrameTransformMatrix")) {
        XReader r(c, file_);
        const std::string at = r.where();
        bind = decompose(readMatrix(r, "frameMatrix"), at);
      }
    }
    const uint32_t bone = addBone(o.name, parent, bind);
    for (const XObject& c : o.children) {
      if (typeIs(c, "Frame")) {
        frame(c, static_cast<int32_t>(bone));
      } else if (typeIs(c, "Mesh")) {
        frameMeshes_.emplace_back(&c, bone);
      } else if (!typeIs(c, "FrameTransformMatrix")) {
        unknown_.insert(c.type);
      }
    }
  }

  // --- Meshes -------------------------------------------------------------

  struct Face {
    std::vector<uint32_t> corners;  // position indices
  };

  std::vector<Face> readFaces(XReader& r, uint32_t vertexCount, const std::string& what) {
    const uint32_t faces = check(r.count(what + " nFaces", kMaxMeshFaces));
    std::vector<Face> out(faces);
    for (uint32_t f = 0; f < faces; ++f) {
      const std::string at = r.where();
      const uint32_t n = check(r.count("the corner count of face " + std::to_string(f), kMaxFaceCorners));
      if (n < 3) fail(at + "face " + std::to_string(f) + " has " + std::to_string(n) + " corners; a face needs 3 to " + std::to_string(kMaxFaceCorners));
      out[f].corners.resize(n);
      for (uint32_t& c : out[f].corners) {
        const std::string here = r.where();
        c = check(r.count("a corner of face " + std::to_string(f), std::numeric_limits<uint32_t>::max()));
        if (c >= vertexCount) {
          fail(here + "face " + std::to_string(f) + " names " + what + " " + std::to_string(c) + ", past the " +
               std::to_string(vertexCount) + " there are");
        }
      }
    }
    return out;
  }

  void mesh(const XObject& o, uint32_t frameBone) {
    XReader r(o, file_);
    const uint32_t nv = check(r.count("nVertices", kMaxMeshVertices));
    std::vector<glm::vec3> positions(nv);
    for (glm::vec3& p : positions) {
      const double x = check(r.number("a vertex")), y = check(r.number("a vertex")), z = check(r.number("a vertex"));
      p = x::pointFromX(x, y, z);
    }
    const std::vector<Face> faces = readFaces(r, nv, "vertex");
    std::vector<glm::vec3> normals;
    std::vector<Face> normalFaces;
    std::vector<glm::vec2> texcoords(nv, glm::vec2(0.0f));
    std::vector<glm::vec4> colors(nv, glm::vec4(1.0f));
    std::vector<uint32_t> faceMaterial(faces.size(), 0);
    std::vector<std::optional<uint32_t>> materials;  // per MeshMaterialList entry
    std::vector<Influences> influences(nv);
    bool skinned = false;
    for (const XObject& c : o.children) {
      XReader cr(c, file_);
      if (typeIs(c, "MeshNormals")) {
        const uint32_t nn = check(cr.count("nNormals", kMaxMeshVertices));
        normals.resize(nn);
        for (glm::vec3& n : normals) {
          const double x = check(cr.number("a normal")), y = check(cr.number("a normal")), z = check(cr.number("a normal"));
          n = x::pointFromX(x, y, z);
        }
        const std::string at = cr.where();
        normalFaces = readFaces(cr, nn, "normal");
        if (normalFaces.size() != faces.size()) {
          fail(at + std::to_string(normalFaces.size()) + " normal faces for the mesh's " + std::to_string(faces.size()) + " faces");
        }
        for (size_t f = 0; f < faces.size(); ++f) {
          if (normalFaces[f].corners.size() != faces[f].corners.size()) {
            fail(at + "normal face " + std::to_string(f) + " has " + std::to_string(normalFaces[f].corners.size()) +
                 " corners, the mesh's face " + std::to_string(faces[f].corners.size()));
          }
        }
      } else if (typeIs(c, "MeshTextureCoords")) {
        const std::string at = cr.where();
        const uint32_t n = check(cr.count("nTextureCoords", kMaxMeshVertices));
        if (n != nv) fail(at + std::to_string(n) + " texture coordinates for " + std::to_string(nv) + " vertices");
        for (glm::vec2& t : texcoords) {
          const double u = check(cr.number("a texture coordinate")), v = check(cr.number("a texture coordinate"));
          t = {static_cast<float>(u), static_cast<float>(v)};  // D3D's v runs down, as the engine's
        }
      } else if (typeIs(c, "MeshVertexColors")) {
        const uint32_t n = check(cr.count("nVertexColors", kMaxMeshVertices));
        for (uint32_t k = 0; k < n; ++k) {
          const std::string at = cr.where();
          const uint32_t v = check(cr.count("a vertex index", std::numeric_limits<uint32_t>::max()));
          if (v >= nv) fail(at + "vertex colour " + std::to_string(k) + " names vertex " + std::to_string(v) + ", past the " + std::to_string(nv) + " there are");
          glm::vec4 col;
          for (int i = 0; i < 4; ++i) col[i] = static_cast<float>(check(cr.number("a colour")));
          colors[v] = col;
        }
      } else if (typeIs(c, "MeshMaterialList")) {
        const uint32_t nm = check(cr.count("nMaterials", 1u << 16));
        const std::string at = cr.where();
        const uint32_t nf = check(cr.count("nFaceIndexes", kMaxMeshFaces));
        if (nf != faces.size() && nf != 1) {
          fail(at + std::to_string(nf) + " face materials for the mesh's " + std::to_string(faces.size()) + " faces");
        }
        for (uint32_t f = 0; f < nf; ++f) {
          const std::string here = cr.where();
          const uint32_t m = check(cr.count("a face material", std::numeric_limits<uint32_t>::max()));
          if (m >= nm) fail(here + "face " + std::to_string(f) + " has material " + std::to_string(m) + " of " + std::to_string(nm));
          if (nf == faces.size()) faceMaterial[f] = m;
          else std::fill(faceMaterial.begin(), faceMaterial.end(), m);
        }
        for (const XObject& m : c.children) {
          if (typeIs(m, "Material")) materials.push_back(material(m));
        }
        for (const x::XReference& ref : c.references) {
          auto it = namedMaterials_.find(ref.name);
          if (it == namedMaterials_.end()) {
            fail(file_ + ": " + ref.where.text() + ": " + label(c) + ": the material reference {" + ref.name + "} names no Material");
          }
          materials.push_back(material(*it->second));
        }
        if (materials.size() < nm) {
          fail(at + "the list names " + std::to_string(nm) + " materials and holds " + std::to_string(materials.size()));
        }
      } else if (typeIs(c, "SkinWeights")) {
        skinned = true;
        skinWeights(c, nv, influences);
      } else if (!typeIs(c, "XSkinMeshHeader") && !typeIs(c, "VertexDuplicationIndices")) {
        unknown_.insert(c.type);
      }
    }
    appendMesh(o, frameBone, positions, faces, normals, normalFaces, texcoords, colors, faceMaterial, materials,
               influences, skinned);
  }

  void skinWeights(const XObject& c, uint32_t nv, std::vector<Influences>& influences) {
    XReader r(c, file_);
    const std::string at = r.where();
    const std::string frameName = check(r.string("transformNodeName"));
    auto bone = boneByName_.find(frameName);
    const bool missing = bone == boneByName_.end();
    const uint32_t n = check(r.count("nWeights", kMaxMeshVertices));
    std::vector<uint32_t> vertices(n);
    for (uint32_t& v : vertices) {
      const std::string here = r.where();
      v = check(r.count("a vertex index", std::numeric_limits<uint32_t>::max()));
      if (v >= nv) fail(here + "vertex index " + std::to_string(v) + " is past the mesh's " + std::to_string(nv) + " vertices");
    }
    std::vector<float> weights(n);
    for (float& w : weights) {
      const std::string here = r.where();
      if (r.atEnd()) fail(here + "weights and vertex indices of different lengths: " + std::to_string(n) + " indices, fewer weights");
      w = static_cast<float>(check(r.number("a weight")));
      if (w < 0) fail(here + "a negative weight");
    }
    const std::string matrixAt = r.where();
    if (r.atEnd()) fail(matrixAt + "the offset matrix is missing (or the weights are fewer than the " + std::to_string(n) + " indices)");
    const glm::mat4 offset = readMatrix(r, "matrixOffset");
    if (!r.atEnd()) fail(r.where() + "more data than nWeights " + std::to_string(n) + " indices, weights and a matrix");
    if (missing) {
      // Exporters do write these (Maya's anim_test.x: joints of an IK chain
      // that were not exported as frames). D3DX would refuse the file; like
      // Assimp we keep the mesh and drop the weights, said once.
      notes_.push_back(at.substr(file_.size() + 2) + "names frame '" + frameName + "', which the file does not have; its " +
                       std::to_string(n) + " weights are dropped (the vertices keep their other bones, or follow the mesh's frame)");
      return;
    }
    if (model_.palette.size() >= scene::kMaxPaletteSize) fail(at + "more palette entries than " + std::to_string(scene::kMaxPaletteSize));
    const auto entry = static_cast<uint16_t>(model_.palette.size());
    model_.palette.push_back({bone->second, offset});
    for (uint32_t k = 0; k < n; ++k) {
      if (weights[k] > 0.0f) influences[vertices[k]].push_back({weights[k], entry});
    }
  }

  std::optional<uint32_t> material(const XObject& m) {
    if (auto it = materialIndex_.find(&m); it != materialIndex_.end()) return it->second;
    XReader r(m, file_);
    scene::Material mat;
    mat.name = m.name.empty() ? "material " + std::to_string(model_.materials.materials.size()) : m.name;
    for (int i = 0; i < 4; ++i) mat.baseColorFactor[i] = static_cast<float>(check(r.number("faceColor")));
    for (const XObject& c : m.children) {
      if (typeIs(c, "TextureFilename")) {
        XReader t(c, file_);
        const std::string at = t.where();
        mat.baseColorTexture = texture(check(t.string("filename")), at);
      }
    }
    const auto index = static_cast<uint32_t>(model_.materials.materials.size());
    model_.materials.materials.push_back(mat);
    materialIndex_[&m] = index;
    return index;
  }

  // The texture file beside the model (x_texture.hpp's rules), decoded once.
  std::optional<uint32_t> texture(std::string name, const std::string& at) {
    if (name.empty()) return std::nullopt;
    if (folder_.empty()) {
      notes_.push_back("textures are not loaded from memory: " + name);
      return std::nullopt;
    }
    const std::filesystem::path path = check(x::findTextureFile(name, at, folder_, options_.allowExternalFiles, notes_));
    std::optional<scene::Texture> t = x::loadTextureFile(path, name, notes_);
    if (!t) return std::nullopt;
    model_.materials.textures.push_back(std::move(*t));
    return static_cast<uint32_t>(model_.materials.textures.size() - 1);
  }

  void appendMesh(const XObject& o, uint32_t frameBone, const std::vector<glm::vec3>& positions,
                  const std::vector<Face>& faces, const std::vector<glm::vec3>& normals,
                  const std::vector<Face>& normalFaces, const std::vector<glm::vec2>& texcoords,
                  const std::vector<glm::vec4>& colors, const std::vector<uint32_t>& faceMaterial,
                  const std::vector<std::optional<uint32_t>>& materials, std::vector<Influences>& influences,
                  bool skinned) {
    scene::SkinnedMesh& out = model_.mesh;
    // Vertices without influence follow the mesh's frame (a rigid mesh, or
    // the unweighted vertices of a skinned one).
    std::optional<uint16_t> rigid;
    auto rigidEntry = [&] {
      if (!rigid) {
        if (model_.palette.size() >= scene::kMaxPaletteSize) fail(file_ + ": more palette entries than the limit");
        rigid = static_cast<uint16_t>(model_.palette.size());
        model_.palette.push_back({frameBone, glm::mat4(1.0f)});
      }
      return *rigid;
    };
    size_t unweighted = 0;
    for (Influences& in : influences) {
      if (in.empty()) {
        in.push_back({1.0f, rigidEntry()});
        if (skinned) ++unweighted;
      }
    }
    if (unweighted) notes_.push_back(label(o) + ": " + std::to_string(unweighted) + " vertices no SkinWeights names follow the mesh's frame");
    // Smooth normals when the mesh has none: area-weighted face normals.
    std::vector<glm::vec3> smooth;
    if (normals.empty()) {
      smooth.assign(positions.size(), glm::vec3(0.0f));
      for (const Face& f : faces) {
        for (size_t k = 1; k + 1 < f.corners.size(); ++k) {
          const glm::vec3 a = positions[f.corners[0]], b = positions[f.corners[k + 1]], c = positions[f.corners[k]];
          const glm::vec3 n = glm::cross(b - a, c - a);
          for (uint32_t v : {f.corners[0], f.corners[k], f.corners[k + 1]}) smooth[v] += n;
        }
      }
      for (glm::vec3& n : smooth) n = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 1, 0);
      notes_.push_back(label(o) + ": no MeshNormals; smooth normals computed");
    }
    // One engine vertex per (position, normal) pair.
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> vertexOf;
    auto vertex = [&](uint32_t p, uint32_t n) {
      const auto key = std::make_pair(p, normals.empty() ? p : n);
      if (auto it = vertexOf.find(key); it != vertexOf.end()) return it->second;
      scene::SkinnedVertex v;
      v.position = positions[p];
      v.normal = normals.empty() ? smooth[p] : normals[n];
      if (glm::length(v.normal) > 0) v.normal = glm::normalize(v.normal);
      else v.normal = glm::vec3(0, 1, 0);
      v.texcoord = texcoords[p];
      v.color = colors[p];
      Influences& in = influences[p];
      std::stable_sort(in.begin(), in.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      const size_t kept = std::min<size_t>(in.size(), scene::kMaxInfluences);
      double sum = 0.0, keptSum = 0.0;
      for (size_t i = 0; i < in.size(); ++i) sum += static_cast<double>(in[i].first);
      for (size_t i = 0; i < kept; ++i) keptSum += static_cast<double>(in[i].first);
      const bool truncated = in.size() > scene::kMaxInfluences;
      const bool offOne = std::abs(sum - 1.0) > 1e-5;
      const bool renormalise = !options_.keepWeights && (offOne || truncated);
      if (truncated) ++truncated_;
      if (offOne) ++(options_.keepWeights ? unnormalised_ : renormalised_);
      std::array<uint16_t, scene::kMaxInfluences> joints{};
      std::array<float, scene::kMaxInfluences> weights{};
      for (size_t i = 0; i < kept; ++i) {
        joints[i] = in[i].second;
        weights[i] = renormalise ? static_cast<float>(static_cast<double>(in[i].first) / keptSum) : in[i].first;
      }
      maxInfluences_ = std::max(maxInfluences_, in.size());
      const auto index = static_cast<uint32_t>(out.vertices.size());
      // Four slots at least; more when a vertex has more (rare: widening is linear).
      if (kept > out.influences) out.setInfluenceSlots(static_cast<uint32_t>(kept));
      out.addVertex(v, std::span<const uint16_t>(joints).first(kept), std::span<const float>(weights).first(kept));
      vertexOf.emplace(key, index);
      return index;
    };
    // Triangles, grouped by material; winding reversed (the z mirror).
    std::vector<uint32_t> order(faces.size());
    for (uint32_t f = 0; f < order.size(); ++f) order[f] = f;
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return faceMaterial[a] < faceMaterial[b]; });
    std::optional<uint32_t> current;
    for (uint32_t f : order) {
      const uint32_t m = faceMaterial[f];
      if (!current || *current != m || out.submeshes.empty()) {
        scene::Submesh s;
        s.firstIndex = static_cast<uint32_t>(out.indices.size());
        s.material = m < materials.size() ? materials[m] : std::nullopt;
        out.submeshes.push_back(s);
        current = m;
      }
      const Face& face = faces[f];
      const std::vector<uint32_t>* nf = normalFaces.empty() ? nullptr : &normalFaces[f].corners;
      // Vertices are made in the face's own corner order (so an unsplit mesh
      // keeps the file's vertex order); the indices run the other way round.
      std::vector<uint32_t> made(face.corners.size());
      for (size_t c = 0; c < face.corners.size(); ++c) made[c] = vertex(face.corners[c], nf ? (*nf)[c] : 0);
      for (size_t k = 1; k + 1 < face.corners.size(); ++k) {
        out.indices.insert(out.indices.end(), {made[0], made[k + 1], made[k]});
        out.submeshes.back().indexCount += 3;
      }
    }
  }

  // --- Animations -----------------------------------------------------------

  void animationSet(const XObject& set) {
    std::vector<const XObject*> parts;
    for (const XObject& c : set.children) {
      if (typeIs(c, "Animation")) parts.push_back(&c);
      else unknown_.insert(c.type);
    }
    animations(parts, set.name.empty() ? "AnimationSet " + std::to_string(model_.animations.size()) : set.name);
  }

  void animations(const std::vector<const XObject*>& parts, const std::string& name) {
    anim::RawAnimation a;
    a.name = name;
    std::set<std::string> animated;
    for (const XObject* part : parts) {
      const XObject& p = *part;
      std::string target;
      if (!p.references.empty()) target = p.references.front().name;
      for (const XObject& c : p.children) {
        if (typeIs(c, "Frame") && target.empty()) target = c.name;  // a nested frame reference
      }
      const std::string at = file_ + ": " + p.where.text() + ": " + label(p) + " (in " + name + "): ";
      if (target.empty()) fail(at + "names no frame ({Name})");
      auto bone = boneByName_.find(target);
      if (bone == boneByName_.end()) fail(at + "animates frame '" + target + "', which the file does not have");
      if (!animated.insert(target).second) {
        notes_.push_back(name + ": a second Animation of frame '" + target + "' is ignored");
        continue;
      }
      anim::RawTrack track;
      track.bone = model_.skeleton.bones[bone->second].name;
      for (const XObject& c : p.children) {
        if (typeIs(c, "AnimationKey")) key(c, track);
        else if (typeIs(c, "AnimationOptions")) options(c, name);
        else if (!typeIs(c, "Frame")) unknown_.insert(c.type);
      }
      a.tracks.push_back(std::move(track));
    }
    model_.animations.push_back(std::move(a));
  }

  void options(const XObject& c, const std::string& name) {
    XReader r(c, file_);
    const uint32_t openClosed = check(r.count("openclosed", 1));
    if (openClosed == 1) openAnimations_.insert(name);
  }

  void key(const XObject& c, anim::RawTrack& track) {
    XReader r(c, file_);
    const std::string at = r.where();
    const uint32_t type = check(r.count("keyType", 4));
    if (type == 3) fail(at + "keyType 3 is not an AnimationKey type (0 rotation, 1 scale, 2 position, 4 matrix)");
    const uint32_t keys = check(r.count("nKeys", anim::kMaxKeysPerChannel));
    const uint32_t want = type == 0 ? 4 : type == 4 ? 16 : 3;
    double previous = -INFINITY;
    for (uint32_t k = 0; k < keys; ++k) {
      const std::string here = r.where();
      const double tick = check(r.number("a key time"));
      if (tick < previous) {
        char text[160];
        std::snprintf(text, sizeof text, "key %u at tick %.10g comes before the one before it (tick %.10g)", k, tick, previous);
        fail(here + text);
      }
      previous = tick;
      const uint32_t n = check(r.count("a key's nValues", 16));
      if (n != want) fail(here + "key " + std::to_string(k) + " has " + std::to_string(n) + " values; keyType " + std::to_string(type) + " takes " + std::to_string(want));
      const auto t = static_cast<float>(tick / ticksPerSecond_);
      if (type == 0) {
        const double w = check(r.number("a rotation")), x = check(r.number("a rotation")), y = check(r.number("a rotation")),
                     z = check(r.number("a rotation"));
        track.rotation.times.push_back(t);
        track.rotation.values.push_back(x::rotationFromX(w, x, y, z));
      } else if (type == 1 || type == 2) {
        const double x = check(r.number("a value")), y = check(r.number("a value")), z = check(r.number("a value"));
        auto& ch = type == 1 ? track.scale : track.translation;
        ch.times.push_back(t);
        ch.values.push_back(type == 1 ? x::scaleFromX(x, y, z) : x::pointFromX(x, y, z));
      } else {
        const anim::Transform trs = decompose(readMatrix(r, "a matrix key"), here);
        track.rotation.times.push_back(t);
        track.rotation.values.push_back(trs.rotation);
        track.translation.times.push_back(t);
        track.translation.values.push_back(trs.translation);
        track.scale.times.push_back(t);
        track.scale.values.push_back(trs.scale);
      }
    }
  }

  void notes() {
    auto& n = model_.importNotes;
    for (const std::string& s : notes_) n.push_back(file_ + ": " + s);
    if (!unknown_.empty()) {
      std::string list;
      for (const std::string& u : unknown_) list += (list.empty() ? "" : ", ") + u;
      n.push_back(file_ + ": templates skipped (not used by skinview): " + list);
    }
    if (truncated_) {
      n.push_back(file_ + ": " + std::to_string(truncated_) + " vertices had more than " +
                  std::to_string(scene::kMaxInfluences) + " influences (up to " + std::to_string(maxInfluences_) +
                  "); the " + std::to_string(scene::kMaxInfluences) + " largest were kept" +
                  (options_.keepWeights ? "" : " and renormalised"));
    }
    if (renormalised_) n.push_back(file_ + ": " + std::to_string(renormalised_) + " vertices had weights not summing to 1; renormalised");
    model_.renormalisedVertices += renormalised_;
    if (unnormalised_) n.push_back(file_ + ": " + std::to_string(unnormalised_) + " vertices have weights not summing to 1, kept as they are");
    for (const std::string& a : openAnimations_) {
      n.push_back(file_ + ": " + a + " is 'open' (AnimationOptions): it plays once and holds its last pose");
    }
  }

  std::string file_;
  std::filesystem::path folder_;
  const XLoadOptions& options_;
  scene::SkinnedModel model_;
  double ticksPerSecond_ = kDefaultTicksPerSecond;
  std::map<std::string, uint32_t> boneByName_;
  std::map<std::string, const XObject*> namedMaterials_;
  std::map<const XObject*, uint32_t> materialIndex_;
  std::vector<std::pair<const XObject*, uint32_t>> frameMeshes_;
  std::optional<uint32_t> root_;
  std::set<std::string> unknown_, openAnimations_;
  std::vector<std::string> notes_;
  size_t truncated_ = 0, renormalised_ = 0, unnormalised_ = 0, maxInfluences_ = 0;
};

}  // namespace

Result<scene::SkinnedModel> parseXModel(std::string_view bytes, const std::string& name,
                                        const std::filesystem::path& folder, const XLoadOptions& options) {
  Result<x::XDocument> doc = x::readXDocument(bytes, name, options.limits);
  if (!doc) return doc.failure();
  return Importer(name, folder, options).run(*doc);
}

Result<scene::SkinnedModel> loadXModel(const std::filesystem::path& path, const XLoadOptions& options) {
  Result<std::string> bytes = readFileBounded(path, options.limits.maxFileBytes, ".x files");
  if (!bytes) return bytes.failure();
  return parseXModel(*bytes, path.filename().string(), path.parent_path().empty() ? "." : path.parent_path(), options);
}

}  // namespace skinview::model
