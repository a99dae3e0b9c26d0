// The tests' check of a caller mistake: the call throws unilight::Error(InvalidArgument) and the
// message names what was wrong.
#pragma once

#include <exception>
#include <string>

#include <gtest/gtest.h>

#include "unilight/error.h"

namespace unilight::test {

// Runs f, expecting unilight::Error(InvalidArgument) with `field` in its message.
template <typename F>
void expectInvalidArgument(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no error for a bad " << field;
  } catch (const unilight::Error& e) {
    EXPECT_EQ(e.kind(), unilight::ErrorKind::InvalidArgument) << e.what();
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message does not name '" << field << "': " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a unilight::Error: " << e.what();
  }
}

}  // namespace unilight::test
