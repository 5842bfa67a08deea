#include "app/messages.hpp"

#include <cstdio>
#include <utility>

#include <fmt/core.h>

namespace skinview::app {
namespace {

std::string& commandWords() {
  static std::string words;
  return words;
}

}  // namespace

void setMessageCommand(std::string command) { commandWords() = std::move(command); }

void printMessage(MessageLevel level, std::string_view text) {
  const char* kind = level == MessageLevel::Warning ? "warning: " : level == MessageLevel::Note ? "note: " : "";
  const std::string& command = commandWords();
  fmt::print(stderr, "skinview{}{}: {}{}\n", command.empty() ? "" : " ", command, kind, text);
}

Outcome Outcome::usage(std::string message) { return Outcome{}.add(std::move(message), kExitUsage); }

Outcome Outcome::failure(std::string message) { return Outcome{}.add(std::move(message), kExitFailure); }

Outcome& Outcome::add(std::string message, ExitCode status) {
  errors_.push_back(std::move(message));
  if (status_ == kExitOk || status_ == kExitValidation) status_ = status;
  return *this;
}

int conclude(const Outcome& outcome) {
  for (const std::string& line : outcome.errors()) printMessage(MessageLevel::Error, line);
  return outcome.status();
}

}  // namespace skinview::app
