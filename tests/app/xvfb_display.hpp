#pragma once
// An Xvfb server of the test's own, for the window tests: started on a free
// display number, waited for until its socket exists, killed at the end. A
// machine without Xvfb fails the test with the package to install (the
// window tests are never skipped).
#include <sys/types.h>

#include <string>

namespace skinview::testing {

class XvfbDisplay {
 public:
  XvfbDisplay();   // ADD_FAILURE()s when the server cannot start
  ~XvfbDisplay();  // stops the server
  XvfbDisplay(const XvfbDisplay&) = delete;
  XvfbDisplay& operator=(const XvfbDisplay&) = delete;

  bool running() const { return pid_ > 0; }
  const std::string& display() const { return display_; }  // ":93"

 private:
  pid_t pid_ = -1;
  std::string display_;
};

}  // namespace skinview::testing
