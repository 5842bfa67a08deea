// Materials, textures and images: the base colour part of glTF's
// metallic-roughness model. An image that could not be loaded is a note, not a
// failure: the material keeps its factor (the glTF samples' own advice for
// viewers).
#include <cmath>
#include <string>

#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

scene::TextureFilter filterOf(int f) {
  return f == TINYGLTF_TEXTURE_FILTER_NEAREST || f == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
                 f == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR
             ? scene::TextureFilter::Nearest
             : scene::TextureFilter::Linear;
}

scene::TextureWrap wrapOf(int w, const std::string& where) {
  switch (w) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT: return scene::TextureWrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return scene::TextureWrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return scene::TextureWrap::MirroredRepeat;
    default: fail(where + ": wrap mode " + std::to_string(w) + " is not a glTF wrap mode");
  }
}

scene::TextureSampler samplerOf(const tinygltf::Model& g, int index, const std::string& where) {
  scene::TextureSampler s;  // glTF's defaults when there is no sampler
  if (index < 0) return s;
  if (static_cast<size_t>(index) >= g.samplers.size()) {
    fail(where + ": sampler " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(g.samplers.size()) + ")");
  }
  const tinygltf::Sampler& gs = g.samplers[static_cast<size_t>(index)];
  const std::string sw = element("samplers", static_cast<size_t>(index));
  if (gs.magFilter >= 0) s.magFilter = filterOf(gs.magFilter);
  if (gs.minFilter >= 0) {
    s.minFilter = filterOf(gs.minFilter);
    switch (gs.minFilter) {
      case TINYGLTF_TEXTURE_FILTER_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_LINEAR: s.mipmapFilter.reset(); break;
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: s.mipmapFilter = scene::TextureFilter::Nearest; break;
      default: s.mipmapFilter = scene::TextureFilter::Linear; break;
    }
  }
  s.wrapS = wrapOf(gs.wrapS, sw + ".wrapS");
  s.wrapT = wrapOf(gs.wrapT, sw + ".wrapT");
  return s;
}

// The image as 8-bit RGBA, or nullopt (with a note) when it was not loaded.
// `lastUser`: no other texture reads the image, so its pixels may be moved
// rather than copied (ctx.takeableImages).
std::optional<scene::Texture> imageOf(ImportContext& ctx, int index, const std::string& where, bool lastUser) {
  const tinygltf::Model& g = ctx.gltf;
  if (index < 0 || static_cast<size_t>(index) >= g.images.size()) {
    fail(where + ": image " + std::to_string(index) + " does not exist (the file has " + std::to_string(g.images.size()) + ")");
  }
  const tinygltf::Image& image = g.images[static_cast<size_t>(index)];
  checkName(ctx, image.name, element("images", static_cast<size_t>(index)));
  scene::Texture t;
  t.name = !image.uri.empty() && image.uri.rfind("data:", 0) != 0 ? image.uri
           : !image.name.empty()                                  ? image.name
                                                                  : element("images", static_cast<size_t>(index));
  const uint64_t texels = uint64_t(image.width > 0 ? image.width : 0) * uint64_t(image.height > 0 ? image.height : 0);
  if (image.image.empty() || texels == 0) {
    ctx.note("images[" + std::to_string(index) + "] ('" + t.name + "') could not be loaded; its materials use their base colour factor alone");
    return std::nullopt;
  }
  if (texels > ctx.limits.maxTextureTexels) fail(where + ": image '" + t.name + "' is " + std::to_string(image.width) + "x" +
                                                   std::to_string(image.height) + ", over the texel limit");
  const int channels = image.component;
  const int bytesPer = image.bits == 16 ? 2 : 1;
  if (channels < 1 || channels > 4 || (image.bits != 8 && image.bits != 16) ||
      image.image.size() != texels * static_cast<uint64_t>(channels * bytesPer)) {
    fail(where + ": image '" + t.name + "' has an unexpected layout (" + std::to_string(channels) + " channels of " +
         std::to_string(image.bits) + " bits)");
  }
  t.width = static_cast<uint32_t>(image.width);
  t.height = static_cast<uint32_t>(image.height);
  if (channels == 4 && bytesPer == 1) {  // what tinygltf decodes most images to: as it is
    if (lastUser && ctx.takeableImages != nullptr) {
      t.rgba = std::move((*ctx.takeableImages)[static_cast<size_t>(index)].image);  // `image` is that same image
    } else {
      t.rgba.assign(image.image.begin(), image.image.end());
    }
    return t;
  }
  t.rgba.resize(texels * 4);
  for (uint64_t p = 0; p < texels; ++p) {
    uint8_t c[4] = {0, 0, 0, 255};
    for (int k = 0; k < channels; ++k) {
      // 16-bit samples keep their high byte (PNG stores them big-endian;
      // stb_image returns native 16-bit values).
      const size_t at = (p * static_cast<uint64_t>(channels) + static_cast<uint64_t>(k)) * static_cast<uint64_t>(bytesPer);
      c[k] = bytesPer == 2 ? static_cast<uint8_t>((image.image[at] | (image.image[at + 1] << 8)) >> 8) : image.image[at];
    }
    if (channels == 1 || channels == 2) {  // grey (+ alpha)
      c[3] = channels == 2 ? c[1] : 255;
      c[1] = c[2] = c[0];
    }
    for (int k = 0; k < 4; ++k) t.rgba[p * 4 + static_cast<uint64_t>(k)] = c[k];
  }
  return t;
}

}  // namespace

namespace {

// KHR_texture_transform: offset, rotation (radians) and scale as the
// extension's matrix, translation * rotation * scale. Non-finite numbers are
// an error naming the property.
glm::mat3 textureTransform(const tinygltf::Value& ext, const std::string& where) {
  // Finite as a float: 1e39 is a finite JSON number but not a float.
  const auto number = [&](const tinygltf::Value& v, const std::string& what) {
    const float f = v.IsNumber() ? static_cast<float>(v.GetNumberAsDouble()) : NAN;
    if (!std::isfinite(f)) fail(where + "." + what + ": not a finite number (as a 32-bit float)");
    return f;
  };
  const auto pair = [&](const char* name, glm::vec2 fallback) {
    if (!ext.Has(name)) return fallback;
    const tinygltf::Value& v = ext.Get(name);
    if (!v.IsArray() || v.ArrayLen() != 2) fail(where + "." + name + ": expected two numbers");
    return glm::vec2(number(v.Get(0), std::string(name) + "[0]"), number(v.Get(1), std::string(name) + "[1]"));
  };
  const glm::vec2 offset = pair("offset", glm::vec2(0.0f)), scale = pair("scale", glm::vec2(1.0f));
  const float rotation = ext.Has("rotation") ? number(ext.Get("rotation"), "rotation") : 0.0f;
  const float c = std::cos(rotation), s = std::sin(rotation);
  const glm::mat3 translate(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 rotate(c, s, 0, -s, c, 0, 0, 0, 1);
  const glm::mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return translate * rotate * scaling;
}

// A material's use of one texture (baseColorTexture, emissiveTexture).
struct TextureUse {
  std::optional<uint32_t> texture;  // ours; nullopt when absent or not loaded
  glm::mat3 uvTransform{1.0f};
  int texCoord = 0;
  bool present = false;  // the material names a texture (loaded or not)
};

// Reads a textureInfo: its texture (loaded once per glTF texture, into
// ctx.out.materials.textures; `textureOf` maps glTF index -> ours, -1 for
// one that could not be loaded), its KHR_texture_transform and texCoord.
// `imageUsers`: by image, the glTF textures not yet loaded that name it.
TextureUse readTextureUse(ImportContext& ctx, const tinygltf::TextureInfo& info, const std::string& where,
                          std::vector<std::optional<int>>& textureOf, std::vector<uint32_t>& imageUsers) {
  const tinygltf::Model& g = ctx.gltf;
  TextureUse use;
  if (info.index < 0) return use;
  use.present = true;
  if (static_cast<size_t>(info.index) >= g.textures.size()) {
    fail(where + ": texture " + std::to_string(info.index) + " does not exist (the file has " +
         std::to_string(g.textures.size()) + ")");
  }
  use.texCoord = info.texCoord;
  if (auto ext = info.extensions.find("KHR_texture_transform"); ext != info.extensions.end()) {
    use.uvTransform = textureTransform(ext->second, where + ".extensions.KHR_texture_transform");
    if (ext->second.Has("texCoord") && ext->second.Get("texCoord").IsInt()) use.texCoord = ext->second.Get("texCoord").Get<int>();
  }
  if (use.texCoord < 0 || use.texCoord > 31) {
    fail(where + ".texCoord: " + std::to_string(use.texCoord) + " is not a TEXCOORD_n set (0..31)");
  }
  std::optional<int>& ours = textureOf[static_cast<size_t>(info.index)];
  if (!ours) {
    const tinygltf::Texture& gt = g.textures[static_cast<size_t>(info.index)];
    const std::string gtw = element("textures", static_cast<size_t>(info.index));
    ours = -1;
    if (gt.source < 0) {
      ctx.note(gtw + " has no image; its materials use their factors alone");
    } else {
      const size_t image = static_cast<size_t>(gt.source);
      const bool lastUser = image < imageUsers.size() && --imageUsers[image] == 0;
      if (std::optional<scene::Texture> t = imageOf(ctx, gt.source, gtw, lastUser)) {
        t->sampler = samplerOf(g, gt.sampler, gtw);
        ours = static_cast<int>(ctx.out.materials.textures.size());
        ctx.out.materials.textures.push_back(std::move(*t));
      }
    }
  }
  if (*ours >= 0) use.texture = static_cast<uint32_t>(*ours);
  return use;
}

}  // namespace

void importMaterials(ImportContext& ctx) {
  const tinygltf::Model& g = ctx.gltf;
  // glTF texture index -> our texture index (-1: not loaded), filled lazily so
  // unused textures cost nothing.
  std::vector<std::optional<int>> textureOf(g.textures.size());
  // Each glTF texture is loaded once (textureOf); the last one to load an
  // image takes its pixels.
  std::vector<uint32_t> imageUsers(g.images.size(), 0);
  for (const tinygltf::Texture& t : g.textures) {
    if (t.source >= 0 && static_cast<size_t>(t.source) < imageUsers.size()) ++imageUsers[static_cast<size_t>(t.source)];
  }
  for (size_t m = 0; m < g.materials.size(); ++m) {
    const tinygltf::Material& gm = g.materials[m];
    const std::string where = element("materials", m);
    checkName(ctx, gm.name, where);
    scene::Material material;
    material.name = gm.name.empty() ? where : gm.name;
    const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4) fail(where + ".pbrMetallicRoughness.baseColorFactor: has " + std::to_string(f.size()) + " numbers; expected 4");
    material.baseColorFactor = {static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]),
                                static_cast<float>(f[3])};
    if (gm.alphaMode == "MASK") {
      material.alphaMode = scene::AlphaMode::Mask;
    } else if (gm.alphaMode == "BLEND") {
      material.alphaMode = scene::AlphaMode::Blend;
    } else if (!gm.alphaMode.empty() && gm.alphaMode != "OPAQUE") {
      fail(where + ".alphaMode: '" + gm.alphaMode + "' is not OPAQUE, MASK or BLEND");
    }
    if (!std::isfinite(gm.alphaCutoff) || gm.alphaCutoff < 0.0) {
      fail(where + ".alphaCutoff: " + std::to_string(gm.alphaCutoff) + " is not a finite number >= 0");
    }
    material.alphaCutoff = static_cast<float>(gm.alphaCutoff);
    material.doubleSided = gm.doubleSided;
    material.unlit = gm.extensions.count("KHR_materials_unlit") > 0;
    if (gm.emissiveFactor.size() == 3) {
      for (size_t c = 0; c < 3; ++c) {
        const auto value = static_cast<float>(gm.emissiveFactor[c]);
        if (!std::isfinite(value) || value < 0.0f) {
          fail(where + ".emissiveFactor[" + std::to_string(c) + "]: not a finite number >= 0 (as a 32-bit float)");
        }
        material.emissiveFactor[static_cast<glm::length_t>(c)] = value;
      }
    }
    // KHR_materials_emissive_strength: the factor scaled (HDR emission; the
    // output clamps as any bright colour does).
    if (auto ext = gm.extensions.find("KHR_materials_emissive_strength"); ext != gm.extensions.end()) {
      const std::string sw = where + ".extensions.KHR_materials_emissive_strength.emissiveStrength";
      if (ext->second.IsObject() && ext->second.Has("emissiveStrength")) {
        const tinygltf::Value& v = ext->second.Get("emissiveStrength");
        const float strength = v.IsNumber() ? static_cast<float>(v.GetNumberAsDouble()) : NAN;
        if (!std::isfinite(strength) || strength < 0.0f) fail(sw + ": not a finite number >= 0 (as a 32-bit float)");
        material.emissiveFactor *= strength;
        if (!std::isfinite(material.emissiveFactor.r + material.emissiveFactor.g + material.emissiveFactor.b)) {
          fail(sw + ": the emissive factor times it is not finite");
        }
      }
    }
    // What a PBR renderer would draw and this one does not, once each.
    for (const auto& [texture, name] : {std::pair{gm.normalTexture.index, "normalTexture"},
                                        std::pair{gm.occlusionTexture.index, "occlusionTexture"},
                                        std::pair{gm.pbrMetallicRoughness.metallicRoughnessTexture.index,
                                                  "metallicRoughnessTexture"}}) {
      if (texture >= 0) {
        ctx.note(std::string(name) + " is not drawn: skinview draws the base colour and emission (" + where +
                 " has one)");
      }
    }
    const TextureUse base =
        readTextureUse(ctx, gm.pbrMetallicRoughness.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture", textureOf,
                       imageUsers);
    // emissiveTexture is a TextureInfo in glTF; tinygltf 2.7 keeps it as one.
    const TextureUse emissive = readTextureUse(ctx, gm.emissiveTexture, where + ".emissiveTexture", textureOf, imageUsers);
    material.baseColorTexture = base.texture;
    material.baseColorUvTransform = base.uvTransform;
    material.emissiveTexture = emissive.texture;
    material.emissiveUvTransform = emissive.uvTransform;
    // One texture coordinate per vertex: the base colour's set, else the
    // emissive texture's. Two different sets: the emissive texture samples
    // the base colour's, and a note says so.
    material.texCoordSet = static_cast<uint32_t>(base.present ? base.texCoord : emissive.texCoord);
    if (base.present && emissive.present && base.texCoord != emissive.texCoord) {
      ctx.note(where + "'s emissive texture uses TEXCOORD_" + std::to_string(emissive.texCoord) +
               " and its base colour TEXCOORD_" + std::to_string(base.texCoord) + "; both sample TEXCOORD_" +
               std::to_string(base.texCoord));
    }
    ctx.out.materials.materials.push_back(std::move(material));
  }
}

}  // namespace skinview::model::gltf
