#include "vs11/source.hpp"

namespace vs11 {

uint32_t SourceManager::addFile(std::string name, std::string_view text) {
  File f;
  f.name = std::move(name);
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    std::string line(text.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    f.lines.push_back(std::move(line));
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  files_.push_back(std::move(f));
  return static_cast<uint32_t>(files_.size() - 1);
}

const std::string& SourceManager::fileName(uint32_t file) const {
  static const std::string unknown = "<unknown>";
  return file < files_.size() ? files_[file].name : unknown;
}

std::string_view SourceManager::lineText(uint32_t file, uint32_t line) const {
  if (file >= files_.size() || line == 0) return {};
  const auto& lines = files_[file].lines;
  return line <= lines.size() ? std::string_view(lines[line - 1]) : std::string_view();
}

}  // namespace vs11
