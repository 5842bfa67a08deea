#include "app/json_report.hpp"

#include <cstdio>
#include <string>

namespace skinview::app {

// Version 1 of every report's schema; a change that removes or renames a
// field raises it (docs/json.md).
constexpr int kSchemaVersion = 1;

nlohmann::json jsonReport(std::string_view command) {
  nlohmann::json j;
  j["schema"] = "skinview." + std::string(command) + "/" + std::to_string(kSchemaVersion);
  j["skinview"] = SKINVIEW_VERSION;
  return j;
}

void printJson(const nlohmann::json& report) {
  // Names and paths may hold bytes that are not UTF-8: replaced, never a throw.
  const std::string text = report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

}  // namespace skinview::app
