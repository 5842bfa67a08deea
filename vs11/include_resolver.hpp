#pragma once
// File access for #include. The preprocessor composes candidate paths (directory of the
// including file, then each -I path) and asks the resolver for their contents, so tests can
// serve in-memory files and the tool can read the disk.
#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace vs11 {

class IncludeResolver {
 public:
  virtual ~IncludeResolver() = default;
  // Contents of the file at `path` (already joined and lexically normalised, '/' separators),
  // or nullopt when it does not exist or cannot be read.
  virtual std::optional<std::string> read(const std::string& path) = 0;
};

// Reads regular files from the file system. A file larger than `maxBytes` is returned cut to
// maxBytes + 1 bytes: never read whole, and still over the preprocessor's maxFileBytes limit
// (pass the same value), which reports it with its size.
class FileSystemIncludeResolver final : public IncludeResolver {
 public:
  explicit FileSystemIncludeResolver(std::size_t maxBytes = std::size_t{1} << 20) : maxBytes_(maxBytes) {}
  std::optional<std::string> read(const std::string& path) override;

 private:
  std::size_t maxBytes_;
};

// Serves files registered with add(); names are normalised the same way as lookups.
class MemoryIncludeResolver final : public IncludeResolver {
 public:
  void add(const std::string& path, std::string text);
  std::optional<std::string> read(const std::string& path) override;

 private:
  std::map<std::string, std::string> files_;
};

// Lexically normalised generic form of a path ("a/./b/../c" -> "a/c").
std::string normalizePath(const std::string& path);
// Joins `name` to the directory part of `file` ("dir/x.vsh" + "y.h" -> "dir/y.h").
std::string siblingPath(const std::string& file, const std::string& name);

}  // namespace vs11
