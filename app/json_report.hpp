#pragma once
// JSON reports (--json; docs/json.md): every report is one object with
// "schema" (the report's name and version, "skinview.diff/1"), "skinview"
// (the program's version) and the command's fields, printed on standard
// output as one document.
#include <string_view>

#include <nlohmann/json.hpp>

namespace skinview::app {

// The first fields of a report of `command` ("diff", "info", ...).
nlohmann::json jsonReport(std::string_view command);

// Prints `report` on standard output, indented, with a newline.
void printJson(const nlohmann::json& report);

}  // namespace skinview::app
