#pragma once
// Result<T>: a value or a readable reason, for failures a user can cause or fix
// (a missing file, no Vulkan device, a bad size). Unexpected failures of Vulkan
// calls throw skinview::gpu::VulkanError instead (see gpu/check.hpp).
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace skinview {

struct Error {
  std::string message;  // complete sentence fragment naming the file, field or call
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

 private:
  std::optional<Error> error_;
};

inline Error makeError(std::string message) { return Error{std::move(message)}; }

}  // namespace skinview
