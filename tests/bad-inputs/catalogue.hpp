#pragma once
// The bad-input catalogue: tests/bad-inputs/cases.json read into cases
// (format: tests/bad-inputs/README.md). Reading never throws and never drops
// an entry: whatever is wrong with the manifest or an entry is kept as a
// problem, so that the test of that entry fails and says what to fix.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skinview::testing {

inline constexpr const char* kInputsPlaceholder = "{in}";   // this folder, tests/bad-inputs
inline constexpr const char* kOutputPlaceholder = "{out}";  // the case's fresh, empty output folder
inline constexpr double kDefaultTimeLimitSeconds = 20.0;

// The groups a case belongs to; the catalogue needs enough of each.
inline const std::vector<std::string>& catalogueGroups() {
  static const std::vector<std::string> groups = {"shaders", "models", "cli"};
  return groups;
}

struct BadInputCase {
  std::string name;   // also the gtest name: letters, digits and '_'
  std::string group;  // one of catalogueGroups()
  std::string about;  // optional: what the case is about
  std::vector<std::string> args;  // after `skinview --validation`, with placeholders
  // Set (a value) or unset (nullopt) for the child only.
  std::map<std::string, std::optional<std::string>> environment;
  int exitCode = -1;
  std::vector<std::string> stderrFragments;  // each must appear in stderr (placeholders expanded)
  double timeLimitSeconds = kDefaultTimeLimitSeconds;
  // Empty when the entry is well-formed; otherwise what is wrong with it.
  std::vector<std::string> problems;
};

struct Catalogue {
  std::string manifestPath;
  std::string inputsFolder;  // what {in} stands for
  std::vector<BadInputCase> cases;
  // Problems of the manifest as a whole (it did not parse, is not an array of
  // cases, ...); when the manifest cannot be read at all, `cases` holds one
  // entry named "manifest" carrying them, so the failure shows up per case too.
  std::vector<std::string> problems;
};

// Reads `manifestPath` (inputs relative to `inputsFolder`).
Catalogue readCatalogue(const std::string& manifestPath, const std::string& inputsFolder);

// tests/bad-inputs/cases.json of this source tree, read once.
const Catalogue& sourceCatalogue();

// `text` with {in} and {out} replaced.
std::string expandPlaceholders(const std::string& text, const std::string& inputsFolder,
                               const std::string& outputFolder);

// The input files a case names: every "{in}/..." in its arguments and
// environment values, expanded (each must exist).
std::vector<std::string> referencedInputs(const BadInputCase& c, const std::string& inputsFolder);

}  // namespace skinview::testing
