#include "engine/model/x/x_texture.hpp"

#include <algorithm>
#include <cstdint>

#include <stb/stb_image.h>

#include "engine/util/text_file.hpp"

namespace skinview::model::x {

namespace fs = std::filesystem;

Result<fs::path> findTextureFile(const std::string& name, const std::string& at, const fs::path& folder,
                                 bool allowExternalFiles, std::vector<std::string>& notes) {
  std::string normal = name;
  std::replace(normal.begin(), normal.end(), '\\', '/');
  while (normal.find("//") != std::string::npos) normal.replace(normal.find("//"), 2, "/");
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(folder, ec);
  fs::path path = fs::weakly_canonical(base / fs::path(normal), ec);
  const bool absolute = fs::path(normal).is_absolute() || (normal.size() > 1 && normal[1] == ':');
  const std::string prefix = base.string() + "/";
  const bool inside = path.string().rfind(prefix, 0) == 0;
  if (absolute || !inside) {
    const fs::path alone = base / fs::path(normal).filename();
    if (fs::exists(alone, ec)) {
      notes.push_back("TextureFilename \"" + name + "\" " + (absolute ? "is absolute" : "leaves the model's folder") +
                      "; using " + alone.filename().string() + " beside the model");
      return alone;
    }
    if (!allowExternalFiles) {
      return makeError(at + "TextureFilename \"" + name + "\" is outside the model's folder", ErrorKind::NotPermitted);
    }
  }
  return path;
}

std::optional<scene::Texture> loadTextureFile(const fs::path& path, const std::string& name,
                                              std::vector<std::string>& notes) {
  Result<std::string> bytes = readFileBounded(path, 256ull << 20, "textures");
  if (!bytes) {
    notes.push_back("texture " + name + " not loaded: " + bytes.error());
    return std::nullopt;
  }
  int w = 0, h = 0, comp = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes->data()),
                                          static_cast<int>(bytes->size()), &w, &h, &comp, 4);
  if (!pixels || w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) > (1u << 26)) {
    if (pixels) stbi_image_free(pixels);
    notes.push_back("texture " + name + " not loaded: it does not decode (or is over 8192x8192)");
    return std::nullopt;
  }
  scene::Texture t;
  t.name = name;
  t.width = static_cast<uint32_t>(w);
  t.height = static_cast<uint32_t>(h);
  t.rgba.assign(pixels, pixels + size_t{t.width} * t.height * 4);
  stbi_image_free(pixels);
  return t;
}

}  // namespace skinview::model::x
