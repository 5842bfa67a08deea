#include "app/option_parsing.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace skinview::app {
namespace {

bool parseUnsigned(std::string_view text, uint64_t& out) {
  if (text.empty() || text.size() > 12) return false;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Result<ImageSize> parseImageSize(const std::string& text, uint32_t maxSide) {
  const std::string range = "width and height must be whole numbers from 1 to " + std::to_string(maxSide);
  const size_t x = text.find_first_of("xX");
  uint64_t w = 0, h = 0;
  if (x == std::string::npos || !parseUnsigned(std::string_view(text).substr(0, x), w) ||
      !parseUnsigned(std::string_view(text).substr(x + 1), h)) {
    return makeError("--size '" + text + "' is not WIDTHxHEIGHT (for example 640x480)");
  }
  if (w < 1 || h < 1 || w > maxSide || h > maxSide) {
    return makeError("--size " + text + " is out of range: " + range);
  }
  return ImageSize{static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

Result<glm::vec4> parseColor(const std::string& text) {
  const std::string form = "use R,G,B[,A] with components from 0 to 1, or #RRGGBB";
  if (text.size() == 7 && text[0] == '#') {
    glm::vec4 c{0.0f, 0.0f, 0.0f, 1.0f};
    for (int i = 0; i < 3; ++i) {
      unsigned value = 0;
      const char* begin = text.data() + 1 + 2 * i;
      auto [end, ec] = std::from_chars(begin, begin + 2, value, 16);
      if (ec != std::errc() || end != begin + 2) return makeError("--background '" + text + "': " + form);
      c[i] = static_cast<float>(value) / 255.0f;
    }
    return c;
  }
  std::vector<float> parts;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // std::from_chars reads the C locale's form whatever the process locale
    // is (strtof would take "0,5" under a German LC_NUMERIC).
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !(value >= 0.0f && value <= 1.0f)) {
      return makeError("--background '" + text + "': " + form);
    }
    parts.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3 && parts.size() != 4) return makeError("--background '" + text + "': " + form);
  return glm::vec4(parts[0], parts[1], parts[2], parts.size() == 4 ? parts[3] : 1.0f);
}

std::string formatImageSize(ImageSize size) { return fmt::format("{}x{}", size.width, size.height); }

std::string formatColor(const glm::vec4& color) {
  std::string text = fmt::format("{:g},{:g},{:g}", static_cast<double>(color.r), static_cast<double>(color.g),
                                 static_cast<double>(color.b));
  if (color.a != 1.0f) text += fmt::format(",{:g}", static_cast<double>(color.a));
  return text;
}

Result<float> parseSeconds(const std::string& option, const std::string& text) {
  float value = 0.0f;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) return makeError(option + " " + text + " is out of range");
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    return makeError(option + " '" + text + "' is not a number of seconds");
  }
  if (!std::isfinite(value)) return makeError(option + " " + text + " is not finite");
  if (value < 0.0f) return makeError(option + " " + text + " is negative (times start at 0 s)");
  return value;
}

}  // namespace skinview::app
