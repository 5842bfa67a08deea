#pragma once
// Result<T>: a value or an Error, for failures a user can cause or fix (a
// missing file, no Vulkan device, a bad size): the engine's one error style
// (docs/architecture.md). The message says what is wrong in the engine's own
// terms (the file and field, the device, the value); the kind says what sort
// of failure it is, for a caller that acts on it (the app turns kinds into
// exit statuses and into the names of its own options). Exceptions are kept
// for what no input can cause: a Vulkan call failing unexpectedly throws
// skinview::gpu::VulkanError (gpu/check.hpp), and a broken internal contract
// (a caller passing a buffer of the wrong size) throws std::logic_error.
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace skinview {

enum class ErrorKind {
  Failed,           // the work could not be done: a file, a model, a shader, a render
  InvalidArgument,  // a value the caller chose is outside what is accepted (a size, a time, a device index)
  NotPermitted,     // the input asks for what the options refuse (a file outside the model's folder)
  Unsupported,      // the device lacks a feature the request needs
  MissingInput,     // the input lacks a part the caller can give separately (a shader's interface file)
  NoDevice,         // the Vulkan loader found no driver, or no device the work can use
};

struct Error {
  std::string message;  // complete sentence fragment naming the file, field or call
  ErrorKind kind = ErrorKind::Failed;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const std::string& error() const { return std::get<Error>(state_).message; }
  ErrorKind errorKind() const { return std::get<Error>(state_).kind; }
  const Error& failure() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_->message; }
  ErrorKind errorKind() const { return error_->kind; }
  const Error& failure() const { return *error_; }

 private:
  std::optional<Error> error_;
};

inline Error makeError(std::string message, ErrorKind kind = ErrorKind::Failed) {
  return Error{std::move(message), kind};
}

}  // namespace skinview
