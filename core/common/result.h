// Error and Result types for recoverable failures (bad input, bad configuration).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace skillscope {

enum class Severity { kWarning, kError };

// What kind of problem an Error is; callers decide from it (the CLI maps it to an exit
// code, docs/cli.md) rather than from the wording or the source of the message.
enum class ErrorCode {
  kFailed,           // unspecified failure
  kInvalidArgument,  // the caller asked for something impossible (a window ending before it starts)
  kNotFound,         // a file, folder, tracker source or team that does not exist
  kDamaged,          // corrupt or truncated input: a log record, a gzip stream, a payload
  kOutOfRange,       // a value outside its allowed range (a config field, a timestamp)
  kInvalidConfig,    // a config file that does not parse or names unknown fields
  kUnsupported,      // a format or version this build does not read (a newer schema)
  kForeign,          // a file of another kind (a SQLite file that is not a skillscope database)
  kIo,               // reading or writing failed (permissions, a full disk)
  kBusy,             // a shared resource stayed locked (a database other runs were writing)
};

// Stable lower-case name ("invalid_argument").
const char* error_code_name(ErrorCode code);

// A problem found in some input: which file, where in it, and what was expected.
struct Error {
  std::string source;                   // file path or config field
  std::optional<std::uint64_t> offset;  // byte offset in the (decompressed) stream
  std::string message;
  Severity severity = Severity::kError;
  ErrorCode code = ErrorCode::kFailed;

  // "path: at byte N: message" (offset omitted when unknown).
  std::string to_string() const;

  // Builders for the common kinds: Error::of(ErrorCode::kDamaged, path, offset, "...").
  static Error of(ErrorCode code, std::string source, std::optional<std::uint64_t> offset,
                  std::string message) {
    Error e{std::move(source), offset, std::move(message)};
    e.code = code;
    return e;
  }
  Error&& with_code(ErrorCode c) && {
    code = c;
    return std::move(*this);
  }
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const Error& error() const { return std::get<Error>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation with no value.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  static Status Ok() { return Status(); }
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace skillscope
