// Checks that a call throws pathcast::Error with a given exit code, place
// and message words.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "base/error.h"

namespace pathcast::testing {

// `place` is the exact "FILE:LINE:COL" (or "FILE") the message must start with.
template <class F>
::testing::AssertionResult throws_error(F&& f, ExitCode code, const std::string& place,
                                        std::initializer_list<const char*> words) {
  try {
    f();
  } catch (const Error& e) {
    const std::string text = e.formatted();
    if (e.code() != code)
      return ::testing::AssertionFailure() << "exit code " << static_cast<int>(e.code()) << ", expected "
                                           << static_cast<int>(code) << ": " << text;
    if (text.rfind(place + ": ", 0) != 0)
      return ::testing::AssertionFailure() << "expected place '" << place << "' in: " << text;
    for (const char* w : words)
      if (text.find(w) == std::string::npos)
        return ::testing::AssertionFailure() << "missing '" << w << "' in: " << text;
    if (text.find('\n') != std::string::npos)
      return ::testing::AssertionFailure() << "not one line: " << text;
    return ::testing::AssertionSuccess() << text;
  }
  return ::testing::AssertionFailure() << "no error thrown";
}

}  // namespace pathcast::testing
