#include "tests/app/xvfb_display.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace skinview::testing {

namespace {

// Starts Xvfb on `display` and waits up to 10 s for its socket. Returns the
// server's pid, 0 when it exited (the display is taken: Xvfb's lock file is
// its own arbiter between concurrent tests), -1 on a timeout.
pid_t startXvfb(const std::string& display, int number) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: Xvfb, quiet, no TCP, a screen larger than any test window.
    if (std::freopen("/dev/null", "w", stdout) == nullptr || std::freopen("/dev/null", "w", stderr) == nullptr) {
      ::_exit(126);
    }
    ::execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "1600x1200x24", "-nolisten", "tcp", "-noreset",
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid < 0) return 0;
  const std::string socket = "/tmp/.X11-unix/X" + std::to_string(number);
  for (int waited = 0; waited < 200; ++waited) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 127 ? -2 : 0;
    if (std::filesystem::exists(socket)) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGTERM);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

}  // namespace

XvfbDisplay::XvfbDisplay() {
  // Display numbers from 90 up, skipping those in use; a number another test
  // takes at the same moment makes our server exit, and the next is tried.
  int number = 90 + static_cast<int>(::getpid() % 50);
  for (int tries = 0; tries < 40; ++tries, ++number) {
    if (std::filesystem::exists("/tmp/.X" + std::to_string(number) + "-lock") ||
        std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(number))) {
      continue;
    }
    const std::string display = ":" + std::to_string(number);
    const pid_t pid = startXvfb(display, number);
    if (pid > 0) {
      pid_ = pid;
      display_ = display;
      return;
    }
    if (pid == -2) {
      ADD_FAILURE() << "cannot run Xvfb: the window tests need it (apt-get install xvfb)";
      return;
    }
    if (pid == -1) {
      ADD_FAILURE() << "Xvfb " << display << " did not create its socket within 10 s";
      return;
    }
  }
  ADD_FAILURE() << "no free X display number for Xvfb from 90 on";
}

XvfbDisplay::~XvfbDisplay() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

}  // namespace skinview::testing
