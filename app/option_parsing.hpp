#pragma once
// Parsing of option values that CLI11 cannot check by itself. Each returns a
// message naming the option and the accepted form on bad input.
#include <glm/glm.hpp>

#include <string>

#include "engine/util/result.hpp"

namespace skinview::app {

struct ImageSize {
  uint32_t width = 0;
  uint32_t height = 0;
};

// "WxH", both from 1 to `maxSide`.
Result<ImageSize> parseImageSize(const std::string& text, uint32_t maxSide);

// "R,G,B" or "R,G,B,A" with components in [0, 1], or "#RRGGBB".
Result<glm::vec4> parseColor(const std::string& text);

// A time in seconds for option `option` (e.g. "--time"): a finite number >= 0.
Result<float> parseSeconds(const std::string& option, const std::string& text);

}  // namespace skinview::app
