#pragma once
// Source files and positions. Every token and IR element carries a SourceLocation; the
// SourceManager owns the text so diagnostics can quote the offending line.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vs11 {

// file: index into SourceManager; line and column are 1-based; line 0 means "no position".
struct SourceLocation {
  uint32_t file = 0;
  uint32_t line = 0;
  uint32_t column = 0;
  bool valid() const { return line != 0; }
};

class SourceManager {
 public:
  // Stores a copy of the text split into lines ('\r' stripped); returns the new file id.
  uint32_t addFile(std::string name, std::string_view text);
  // Name of a file id; an unknown id yields "<unknown>".
  const std::string& fileName(uint32_t file) const;
  // Text of a 1-based line without its newline; empty when out of range.
  std::string_view lineText(uint32_t file, uint32_t line) const;
  std::size_t fileCount() const { return files_.size(); }

 private:
  struct File {
    std::string name;
    std::vector<std::string> lines;
  };
  std::vector<File> files_;
};

}  // namespace vs11
