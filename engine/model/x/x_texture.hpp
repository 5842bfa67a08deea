#pragma once
// The texture files of a .x model (TextureFilename): where a name leads, by
// the importer's rules, and its pixels.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/material.hpp"
#include "engine/util/result.hpp"

namespace skinview::model::x {

// The file `name` (as the .x file spells it, '\\' or '/') names beside a model
// in `folder`. A path that leaves the folder (absolute, "..") is looked up by
// its file name in the folder first (an absolute path from another machine,
// "C:\\art\\skin.bmp"), with a note in `notes`; failing that it is refused
// with ErrorKind::NotPermitted (the message starts with `at`) unless
// `allowExternalFiles`.
Result<std::filesystem::path> findTextureFile(const std::string& name, const std::string& at,
                                              const std::filesystem::path& folder, bool allowExternalFiles,
                                              std::vector<std::string>& notes);

// The file's pixels as RGBA8 (at most 256 MiB read, 8192x8192 decoded);
// nothing, with a note naming the texture, when it cannot be read or decoded.
std::optional<scene::Texture> loadTextureFile(const std::filesystem::path& path, const std::string& name,
                                              std::vector<std::string>& notes);

}  // namespace skinview::model::x
