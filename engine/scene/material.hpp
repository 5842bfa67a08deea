#pragma once
// Materials as the renderer draws them: glTF's metallic-roughness base colour
// only (factor times texture times vertex colour), with the texture's sampler.
// Importers fill a MaterialLibrary; meshes refer to it by index through
// Submesh. Everything here is plain host data: no Vulkan.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace skinview::scene {

enum class TextureFilter { Nearest, Linear };
enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };

// glTF sampler semantics; the defaults are what glTF says when a texture has
// no sampler (linear, mipmapped, repeat).
struct TextureSampler {
  TextureFilter magFilter = TextureFilter::Linear;
  TextureFilter minFilter = TextureFilter::Linear;
  // Minification between mip levels; nullopt means the texture is sampled
  // without mipmaps (glTF's plain NEAREST or LINEAR minFilter).
  std::optional<TextureFilter> mipmapFilter = TextureFilter::Linear;
  TextureWrap wrapS = TextureWrap::Repeat;
  TextureWrap wrapT = TextureWrap::Repeat;
};

// A decoded image, 8-bit RGBA, rows top to bottom (glTF's texcoord (0, 0) is
// the first texel of the first row). Colour values are sRGB-encoded as stored.
struct Texture {
  std::string name;  // for messages: the image's name or URI
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes
  TextureSampler sampler;
};

// glTF 2.0, 3.9.4: how the base colour's alpha is used. Opaque ignores it;
// Mask draws a fragment only where alpha >= alphaCutoff (hair cards,
// eyelashes); Blend composites it over what is behind (after the opaque
// draws, back to front).
enum class AlphaMode { Opaque, Mask, Blend };
const char* alphaModeName(AlphaMode mode);  // "OPAQUE", "MASK", "BLEND"

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  std::optional<uint32_t> baseColorTexture;  // index into MaterialLibrary::textures
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;  // Mask only; glTF's default
  // glTF 2.0, 3.9.5: back faces are drawn too, lit from their own side
  // (the normal flipped). Otherwise they are culled.
  bool doubleSided = false;
  // KHR_materials_unlit: the base colour alone, no light.
  bool unlit = false;
  // KHR_texture_transform of the base colour texture: texture coordinates
  // are (this * (u, v, 1)).xy, offset * rotation * scale (identity without it).
  glm::mat3 baseColorUvTransform{1.0f};
  glm::vec3 emissiveFactor{0.0f};  // linear, added to the lit colour (glTF emissiveFactor)
  // The emissive texture (index into MaterialLibrary::textures; colour
  // data, decoded from sRGB like the base colour): its texel times
  // emissiveFactor is added. Its KHR_texture_transform as above.
  std::optional<uint32_t> emissiveTexture = std::nullopt;
  glm::mat3 emissiveUvTransform{1.0f};
  // The TEXCOORD_n set the textures sample (glTF texCoord, or
  // KHR_texture_transform's): the importer gives each vertex of a submesh
  // with this material that set as its texture coordinate.
  uint32_t texCoordSet = 0;
};

// The first texture `material` names (base colour, then emissive) that a
// library of `textureCount` textures does not have.
inline std::optional<uint32_t> missingTexture(const Material& material, size_t textureCount) {
  for (const std::optional<uint32_t>& t : {material.baseColorTexture, material.emissiveTexture}) {
    if (t && *t >= textureCount) return t;
  }
  return std::nullopt;
}

struct MaterialLibrary {
  std::vector<Material> materials;
  std::vector<Texture> textures;
  bool empty() const { return materials.empty(); }
};

// `library` without its textures' pixels; names, sizes and samplers stay.
// For a caller whose textures are on the device already (render::
// SceneRenderer reads them in create() alone): swapped in for the original,
// it frees the pixels with the original's last owner. A renderer made from it
// refuses it, as any texture whose pixels are not width * height * 4 bytes.
inline std::shared_ptr<const MaterialLibrary> withoutTexturePixels(const MaterialLibrary& library) {
  MaterialLibrary copy;
  copy.materials = library.materials;
  copy.textures.reserve(library.textures.size());
  for (const Texture& t : library.textures) copy.textures.push_back({t.name, t.width, t.height, {}, t.sampler});
  return std::make_shared<const MaterialLibrary>(std::move(copy));
}

// A run of a mesh's triangle-list indices drawn with one material.
struct Submesh {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  // Index into the MaterialLibrary; nullopt: the renderer's default look (the
  // skin-like albedo of the built-in arm), texture white.
  std::optional<uint32_t> material;
};

}  // namespace skinview::scene
