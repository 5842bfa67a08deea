#include "vs11/include_resolver.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>

namespace vs11 {

std::string normalizePath(const std::string& path) {
  return std::filesystem::path(path).lexically_normal().generic_string();
}

std::string siblingPath(const std::string& file, const std::string& name) {
  std::filesystem::path n(name);
  if (n.is_absolute()) return normalizePath(name);
  return normalizePath((std::filesystem::path(file).parent_path() / n).generic_string());
}

std::optional<std::string> FileSystemIncludeResolver::read(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // Sized by the file (a regular file's size is known), never more than maxBytes + 1.
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  std::string text(static_cast<std::size_t>(std::min<std::uintmax_t>(size, std::uintmax_t{maxBytes_} + 1)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return std::nullopt;
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

void MemoryIncludeResolver::add(const std::string& path, std::string text) {
  files_[normalizePath(path)] = std::move(text);
}

std::optional<std::string> MemoryIncludeResolver::read(const std::string& path) {
  auto it = files_.find(normalizePath(path));
  if (it == files_.end()) return std::nullopt;
  return it->second;
}

}  // namespace vs11
