#pragma once
// Option values CLI11 cannot check by itself: each parser returns a message
// naming the option and the accepted form on bad input, and addParsedOption
// registers an option whose text one of them turns into a typed value while
// CLI11 parses the command line.
#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include <string>
#include <utility>

#include "engine/util/result.hpp"

namespace skinview::app {

struct ImageSize {
  uint32_t width = 0;
  uint32_t height = 0;
};

// Registers option `name`, whose text `parse` (std::string -> Result<T>)
// checks and converts into `target` (a T, or a std::optional<T> that stays
// empty while the option is absent). A parse error becomes CLI11's
// ValidationError with the parser's message, so it is a command-line error
// (exit status 2) reported before the command runs. `target` must outlive the
// parse.
template <typename Target, typename Parse>
CLI::Option* addParsedOption(CLI::App& cmd, const std::string& name, Target& target, Parse parse,
                             const std::string& help) {
  return cmd.add_option_function<std::string>(
      name,
      [&target, parse](const std::string& text) {
        auto parsed = parse(text);
        if (!parsed) throw CLI::ValidationError(parsed.error());
        target = std::move(parsed).value();
      },
      help);
}

// "WxH", both from 1 to `maxSide`.
Result<ImageSize> parseImageSize(const std::string& text, uint32_t maxSide);

// "R,G,B" or "R,G,B,A" with components in [0, 1], or "#RRGGBB".
Result<glm::vec4> parseColor(const std::string& text);

// The forms above for help texts: "640x480"; "0.11,0.12,0.14" (alpha only when
// it is not 1; as short as %g writes it).
std::string formatImageSize(ImageSize size);
std::string formatColor(const glm::vec4& color);

// A time in seconds for option `option` (e.g. "--time"): a finite number >= 0.
Result<float> parseSeconds(const std::string& option, const std::string& text);

}  // namespace skinview::app
