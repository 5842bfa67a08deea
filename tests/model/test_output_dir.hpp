#pragma once
// A fresh, empty folder for a model test's files, under the suite's own output
// directory (SKINVIEW_TEST_OUTPUT_DIR, set by skinview_add_test). model_tests
// links engine_core alone, not the process runner of tests/support.
#include <filesystem>
#include <string>

namespace skinview::testing {

inline std::string freshModelTestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace skinview::testing
