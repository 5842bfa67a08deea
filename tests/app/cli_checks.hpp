#pragma once
// What the CLI tests share: running skinview as a user would (validation
// on, so that a validation message turns exit status 0 into 3, which the
// tests see), a substring expectation that prints the whole output, and the
// paths of our shaders and the shared models. Header-only: it uses the test
// executable's SKINVIEW_SOURCE_DIR.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "tests/support/run_process.hpp"

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)

namespace skinview::testing {

inline ProcessResult runSkinview(std::vector<std::string> args, const std::map<std::string, std::string>& env = {}) {
  args.insert(args.begin(), {skinviewPath(), "--validation"});
  return runProcess(args, env);
}

// shaders/skin/NAME
inline std::string ourShader(const std::string& name) {
  return std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/" + name;
}

// ../shared/models/RELATIVE, beside the checkout
inline std::string sharedModel(const std::string& relative) {
  return std::string(SKINVIEW_SOURCE_DIR) + "/../shared/models/" + relative;
}

}  // namespace skinview::testing
