// EXPECT_UNILIGHT_ERROR(statement, kind, {"part", ...}): the statement throws unilight::Error of
// that kind whose message contains every part (the file's path, the problem). Set
// UNILIGHT_PRINT_ERRORS=1 to print every message.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "unilight/error.h"

namespace unilight::testing {

inline ::testing::AssertionResult throwsError(const std::function<void()>& run, ErrorKind kind,
                                              std::initializer_list<std::string> parts) {
  try {
    run();
  } catch (const Error& e) {
    std::string message = e.what();
    if (std::getenv("UNILIGHT_PRINT_ERRORS")) std::printf("    %s\n", message.c_str());  // to read them
    if (e.kind() != kind)
      return ::testing::AssertionFailure() << "wrong ErrorKind " << int(e.kind()) << ": " << message;
    for (const std::string& part : parts)
      if (message.find(part) == std::string::npos)
        return ::testing::AssertionFailure() << "message lacks \"" << part << "\": " << message;
    return ::testing::AssertionSuccess() << message;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-unilight exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace unilight::testing

#define EXPECT_UNILIGHT_ERROR(statement, kind, ...) \
  EXPECT_TRUE(::unilight::testing::throwsError([&] { (void)(statement); }, kind, __VA_ARGS__))
