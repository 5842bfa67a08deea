// Runs every case of the bad-input catalogue (cases.json, README.md) through
// the skinview executable: one test per case, named after it. A bad input must
// give its exit status and a message with the expected fragments, within its
// time limit, with no crash, sanitizer report or half-written output.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tests/bad-inputs/catalogue.hpp"
#include "tests/support/run_process.hpp"

namespace skinview::testing {

// gtest prints a case by its name (in ctest's test names too), not its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

namespace {

namespace fs = std::filesystem;

// Minimum size of the catalogue, as issue 9 asks.
constexpr size_t kMinimumCases = 40;
constexpr size_t kMinimumCasesPerGroup = 10;
// Inputs are hand-made and small (README.md).
constexpr uintmax_t kMaximumInputBytes = 8192;
// timeout(1), which runProcess runs the child under, exits 124 when it stops it.
constexpr int kTimedOutExitCode = 124;

// Text a crash, an abort or a sanitizer leaves on the terminal.
const char* const kCrashTexts[] = {"AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer",
                                   "runtime error:",   "terminate called", "Segmentation fault",
                                   "Assertion `",      "Aborted",          "core dumped",
                                   "stack smashing"};

std::string shellQuoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
                        std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command as one can paste it into a shell to see the behaviour (env
// takes its -u options before any NAME=VALUE, as runProcess does).
std::string commandLine(const std::vector<std::string>& argv, const std::map<std::string, std::string>& environment) {
  std::string unset, set;
  for (const auto& [key, value] : environment) {
    if (value.empty()) unset += "-u " + key + " ";
    if (!value.empty()) set += key + "=" + shellQuoted(value) + " ";
  }
  std::string line = environment.empty() ? "" : "env " + unset + set;
  for (const std::string& a : argv) line += shellQuoted(a) + " ";
  return line;
}

std::string howItEnded(int exitCode) {
  if (exitCode == kTimedOutExitCode) return "timed out (stopped by runProcess's limit): a hang";
  if (exitCode > 128) {
    const int signal = exitCode - 128;
    const char* name = ::strsignal(signal);
    return "killed by signal " + std::to_string(signal) + " (" + (name ? name : "?") + "): a crash";
  }
  return "exit status " + std::to_string(exitCode);
}

std::vector<std::string> filesUnder(const fs::path& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    files.push_back(fs::relative(it->path(), folder).string());
  }
  return files;
}

// Every way the run fell short of the case (`fragments`: its stderr fragments
// expanded), in words; empty when it passed.
std::vector<std::string> failuresOf(const BadInputCase& c, const std::vector<std::string>& fragments,
                                    const ProcessResult& r, double seconds, const fs::path& out) {
  std::vector<std::string> failures;
  if (r.exitCode != c.exitCode) {
    failures.push_back("expected exit status " + std::to_string(c.exitCode) + ", got " + howItEnded(r.exitCode));
  }
  for (const std::string& fragment : fragments) {
    if (r.err.find(fragment) == std::string::npos) failures.push_back("stderr lacks \"" + fragment + "\"");
  }
  for (const char* crash : kCrashTexts) {
    if (r.err.find(crash) != std::string::npos || r.out.find(crash) != std::string::npos) {
      failures.push_back(std::string("the output shows a crash or sanitizer report: \"") + crash + "\"");
    }
  }
  if (seconds > c.timeLimitSeconds) {
    failures.push_back("took " + std::to_string(seconds) + " s, over the case's limit of " +
                       std::to_string(c.timeLimitSeconds) + " s");
  }
  if (const std::vector<std::string> written = filesUnder(out); !written.empty()) {
    failures.push_back("the output folder is not empty after a failure: something was written (" +
                       std::to_string(written.size()) + " entries, the first " + written.front() + ")");
  }
  return failures;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, FailsCleanlyWithItsMessage) {
  const BadInputCase& c = GetParam();
  const Catalogue& catalogue = sourceCatalogue();
  for (const std::string& problem : c.problems) ADD_FAILURE() << catalogue.manifestPath << ": " << c.name << ": " << problem;
  if (!c.problems.empty()) return;
  for (const std::string& input : referencedInputs(c, catalogue.inputsFolder)) {
    ASSERT_TRUE(fs::exists(input)) << c.name << ": the input " << input << " does not exist";
  }

  const std::string out = freshOutputDir("bad-inputs/" + c.name);
  const auto expand = [&](const std::string& text) { return expandPlaceholders(text, catalogue.inputsFolder, out); };
  std::vector<std::string> argv = {skinviewPath(), "--validation"};
  for (const std::string& a : c.args) argv.push_back(expand(a));
  std::map<std::string, std::string> environment;  // runProcess: an empty value unsets
  for (const auto& [key, value] : c.environment) environment[key] = value ? expand(*value) : std::string();

  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r = runProcess(argv, environment);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::string> fragments;
  for (const std::string& fragment : c.stderrFragments) fragments.push_back(expand(fragment));
  const std::vector<std::string> failures = failuresOf(c, fragments, r, seconds, out);
  if (failures.empty()) return;
  std::string report;
  for (const std::string& f : failures) report += "  - " + f + "\n";
  ADD_FAILURE() << "bad-input case " << c.name << (c.about.empty() ? "" : " (" + c.about + ")") << ":\n"
                << report << "command:\n  " << commandLine(argv, environment) << "\n" << howItEnded(r.exitCode)
                << " after " << seconds << " s\n--- stdout ---\n" << r.out << "--- stderr ---\n" << r.err;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(sourceCatalogue().cases),
                         [](const ::testing::TestParamInfo<BadInputCase>& entry) { return entry.param.name; });

TEST(BadInputRunner, NamesCrashesAndHangs) {
  EXPECT_NE(howItEnded(128 + SIGSEGV).find("signal 11"), std::string::npos);
  EXPECT_NE(howItEnded(128 + SIGABRT).find("a crash"), std::string::npos);
  EXPECT_NE(howItEnded(kTimedOutExitCode).find("a hang"), std::string::npos);
  EXPECT_EQ(howItEnded(2), "exit status 2");
}

TEST(BadInputCatalogue, ParsesWithEveryEntryComplete) {
  const Catalogue& catalogue = sourceCatalogue();
  for (const std::string& problem : catalogue.problems) ADD_FAILURE() << problem;
}

TEST(BadInputCatalogue, IsLargeEnoughInEveryGroup) {
  const Catalogue& catalogue = sourceCatalogue();
  EXPECT_GE(catalogue.cases.size(), kMinimumCases) << catalogue.manifestPath;
  std::map<std::string, size_t> perGroup;
  for (const BadInputCase& c : catalogue.cases) ++perGroup[c.group];
  for (const std::string& group : catalogueGroups()) {
    EXPECT_GE(perGroup[group], kMinimumCasesPerGroup) << "group " << group;
  }
}

TEST(BadInputCatalogue, InputsExistAndAreSmall) {
  const Catalogue& catalogue = sourceCatalogue();
  for (const BadInputCase& c : catalogue.cases) {
    for (const std::string& input : referencedInputs(c, catalogue.inputsFolder)) {
      EXPECT_TRUE(fs::exists(input)) << c.name << ": the input " << input << " does not exist";
    }
  }
  std::error_code ec;
  for (fs::recursive_directory_iterator it(catalogue.inputsFolder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file() || name == "cases.json" || name == "README.md" || name.ends_with(".cpp") ||
        name.ends_with(".hpp") || name == "CMakeLists.txt") {
      continue;
    }
    EXPECT_LE(it->file_size(), kMaximumInputBytes) << it->path() << " is not a small hand-made input";
  }
  EXPECT_FALSE(ec) << catalogue.inputsFolder << ": " << ec.message();
}

// The placeholders and input references, on a manifest written here.
TEST(BadInputCatalogue, ReaderReportsBrokenEntries) {
  const fs::path folder = freshOutputDir("bad-inputs-reader");
  const fs::path manifest = folder / "cases.json";
  std::ofstream(manifest) << R"({"cases": [
    {"name": "good", "group": "cli", "args": ["info", "{in}/m.gltf", "--out", "{out}/x"], "exit": 1,
     "stderr": ["m.gltf"], "env": {"A": "1", "B": null}},
    {"name": "good", "group": "cli", "args": ["x"], "exit": 1, "stderr": ["x"]},
    {"group": "nowhere", "args": "render", "exit": 0, "stderr": [""], "stdrr": ["typo"], "env": {"C": ""}}
  ]})";
  const Catalogue c = readCatalogue(manifest.string(), "/IN");
  ASSERT_EQ(c.cases.size(), 3u);
  EXPECT_TRUE(c.cases[0].problems.empty());
  EXPECT_EQ(referencedInputs(c.cases[0], "/IN"), std::vector<std::string>{"/IN/m.gltf"});
  EXPECT_EQ(expandPlaceholders(c.cases[0].args[3], "/IN", "/OUT"), "/OUT/x");
  EXPECT_EQ(c.cases[0].environment.at("A"), std::optional<std::string>("1"));
  EXPECT_EQ(c.cases[0].environment.at("B"), std::nullopt);
  EXPECT_EQ(c.cases[1].problems.size(), 1u) << "a repeated name";
  EXPECT_NE(c.cases[1].name, "good");
  // No name, a bad group, args not an array, exit 0, an empty fragment, a typo, an empty value.
  EXPECT_EQ(c.cases[2].problems.size(), 7u);
  EXPECT_EQ(c.problems.size(), 8u);

  std::ofstream(manifest) << "{\"cases\": [";
  const Catalogue broken = readCatalogue(manifest.string(), "/IN");
  ASSERT_EQ(broken.cases.size(), 1u) << "a manifest that does not parse is still a failing case";
  EXPECT_FALSE(broken.cases[0].problems.empty());
  EXPECT_FALSE(broken.problems.empty());
}

}  // namespace
}  // namespace skinview::testing
