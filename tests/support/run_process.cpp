#include "tests/support/run_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace skinview::testing {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string skinviewPath() { return SKINVIEW_EXECUTABLE; }

std::string freshOutputDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::map<std::string, std::string>& environment) {
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "process";
  std::filesystem::create_directories(dir);
  // Unique across the processes CTest runs in parallel.
  const std::string stem = (dir / ("run-" + std::to_string(::getpid()) + "-" + std::to_string(++counter))).string();

  std::string command = "env";
  // env takes its -u options before any NAME=VALUE.
  for (const auto& [key, value] : environment) {
    if (value.empty()) command += " -u " + key;
  }
  for (const auto& [key, value] : environment) {
    if (!value.empty()) command += " " + quote(key + "=" + value);
  }
  command += " timeout 120";
  for (const std::string& a : argv) command += " " + quote(a);
  command += " </dev/null >" + quote(stem + ".out") + " 2>" + quote(stem + ".err");

  ProcessResult result;
  const int status = std::system(command.c_str());
  if (status != -1 && WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (status != -1 && WIFSIGNALED(status)) result.exitCode = 128 + WTERMSIG(status);
  result.out = slurp(stem + ".out");
  result.err = slurp(stem + ".err");
  return result;
}

}  // namespace skinview::testing
