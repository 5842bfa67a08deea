#pragma once
// How the app speaks. Every line skinview writes on stderr about its own work
// goes through printMessage, the one place that puts the "skinview COMMAND: "
// prefix on it. Every command ends in an Outcome, which main turns into those
// lines and the exit status (app/exit_codes.hpp) in one place, conclude().
// Reports a command is asked for (stdout) and the progress bar are not
// messages.
#include <string>
#include <string_view>
#include <vector>

#include "app/exit_codes.hpp"

namespace skinview::app {

enum class MessageLevel { Error, Warning, Note };

// The command's words in the prefix ("render", "shader run"); main sets it once
// the command line is parsed. Empty (before that): "skinview: ".
void setMessageCommand(std::string command);

// Writes "skinview COMMAND: [warning: |note: ]TEXT" and a newline on stderr.
void printMessage(MessageLevel level, std::string_view text);
inline void printWarning(std::string_view text) { printMessage(MessageLevel::Warning, text); }
inline void printNote(std::string_view text) { printMessage(MessageLevel::Note, text); }

// What a command gives main: an exit status and the error lines that explain
// it, in order. A verdict the command printed itself as its report (compare's
// FAIL) is a plain kExitFailure with no lines.
class [[nodiscard]] Outcome {
 public:
  Outcome(ExitCode status = kExitOk) : status_(status) {}  // NOLINT: implicit by design
  static Outcome usage(std::string message);    // the command line is wrong: exit 2
  static Outcome failure(std::string message);  // the work failed: exit 1

  // One more error line; the status becomes `status` unless it already says
  // a failure (usage and failure outrank the validation status).
  Outcome& add(std::string message, ExitCode status);

  ExitCode status() const { return status_; }
  bool ok() const { return status_ == kExitOk; }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  ExitCode status_ = kExitOk;
  std::vector<std::string> errors_;
};

// main's last step: prints the outcome's error lines and returns its status.
int conclude(const Outcome& outcome);

}  // namespace skinview::app
