// SPDX-License-Identifier: BSD-3-Clause
// Errors as values for every host-side loader and program (companion, hil,
// tools): a result is either a value or an Error that names where and what
// (file, line, key, problem). Header-only, no dependencies; the firmware
// does not use it (it has no heap and no std::string).
//
// value(), * and -> on an error are a checked failure, not undefined
// behaviour: the program prints the error and aborts (a bug in the caller,
// who must test ok() first), so a fuzzer or a test sees it at once.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace perch::util {

struct Error {
  std::string file;     // empty when not from a file
  int line = 0;         // 1-based; 0: unknown or whole file
  std::string key;      // dotted path, e.g. "locations[2].approx_ned_m"
  std::string problem;  // what is wrong, with the value seen

  // "file:line: key: problem", leaving out what is empty.
  std::string message() const {
    std::string m;
    if (!file.empty()) {
      m = file;
      if (line > 0) m += ":" + std::to_string(line);
      m += ": ";
    }
    if (!key.empty()) m += key + ": ";
    return m + problem;
  }
  // The same text, under the name hil's programs print it with.
  std::string to_string() const { return message(); }
};

// One message per line.
inline std::string format_errors(const std::vector<Error>& errors) {
  std::string s;
  for (const Error& e : errors)
    s += e.message() + "\n";
  return s;
}

[[noreturn]] inline void expected_failed(const std::string& message) {
  std::fprintf(stderr, "perch: value() of a failed Expected: %s\n", message.c_str());
  std::fflush(stderr);
  std::abort();
}

template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Expected(Error error)                            // NOLINT(google-explicit-constructor)
      : error_(std::move(error)), text_(error_.message()) {}

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return checked(); }
  T& value() & { return checked(); }
  T&& value() && { return std::move(checked()); }
  const T* operator->() const { return &checked(); }
  T* operator->() { return &checked(); }
  const T& operator*() const { return checked(); }
  T& operator*() { return checked(); }
  // The error's message (empty when ok), and the error itself.
  const std::string& error() const { return text_; }
  const Error& error_detail() const { return error_; }

 private:
  const T& checked() const {
    if (!value_) expected_failed(text_);
    return *value_;
  }
  T& checked() {
    if (!value_) expected_failed(text_);
    return *value_;
  }
  std::optional<T> value_;
  Error error_;
  std::string text_;
};

// An error that is only a message (it already says where).
inline Error make_error(std::string message) {
  Error e;
  e.problem = std::move(message);
  return e;
}
inline Error make_error(std::string file, int line, std::string key, std::string problem) {
  return Error{std::move(file), line, std::move(key), std::move(problem)};
}

// For operations that return nothing but may fail.
struct Done {};
using Status = Expected<Done>;
inline Status ok_status() {
  return Done{};
}

}  // namespace perch::util
