#pragma once
// Runs a program (the skinview executable) as a user would, capturing its
// exit status, standard output and standard error.
#include <map>
#include <string>
#include <vector>

namespace skinview::testing {

struct ProcessResult {
  int exitCode = -1;  // the exit status, or 128 + signal when killed
  std::string out;
  std::string err;
};

// `environment` entries are set for the child only (an empty value unsets).
// The child gets a 120 s limit (timeout(1)), so a hang fails instead of blocking.
ProcessResult runProcess(const std::vector<std::string>& argv,
                         const std::map<std::string, std::string>& environment = {});

// The built skinview executable.
std::string skinviewPath();

// A fresh, empty folder under the test output directory for `name`.
std::string freshOutputDir(const std::string& name);

}  // namespace skinview::testing
