#pragma once
// Expects `f` to throw an Error whose message contains every one of `parts`; the
// failure names the missing part and prints the whole message.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace ptvr::test {

template <class F>
void expectError(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

}  // namespace ptvr::test
