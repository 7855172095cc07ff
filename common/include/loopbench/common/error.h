// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

namespace loopbench {

/// Bad user input: a file, the place in it and what is wrong. Thrown at load time, caught at
/// the episode boundary or in main.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string place_;
  std::string reason_;
};

namespace internal {
[[noreturn]] void AssertionFailed(const char* condition, const char* file, int line);
}  // namespace internal

}  // namespace loopbench

/// Checks an internal invariant (our bug if it fails); always on, aborts with the location.
#define LOOPBENCH_DEMAND(condition)   \
  ((condition) ? static_cast<void>(0) \
               : ::loopbench::internal::AssertionFailed(#condition, __FILE__, __LINE__))
