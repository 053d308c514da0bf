// Test helper: builds a block through the harness and checks it is refused with a
// ParamError that names the right parameter and says why.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>

#include "framework/error.h"
#include "framework/testing/block_harness.h"

namespace blocksim::test_support {

// Succeeds when constructing `type` with `params` throws ParamError for `param`, with a
// message that quotes the parameter ('name') and matches the regex `why`.
inline ::testing::AssertionResult rejects_param(const std::string& type,
                                                const std::map<std::string, std::string>& params,
                                                const std::string& param, const std::string& why) {
  try {
    blocksim::testing::BlockHarness h(type, params);
  } catch (const ParamError& e) {
    std::string msg = e.what();
    if (e.param() != param)
      return ::testing::AssertionFailure()
             << "error is about '" << e.param() << "', expected '" << param << "': " << msg;
    if (msg.find("'" + param + "'") == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name '" << param << "': " << msg;
    if (!std::regex_search(msg, std::regex(why)))
      return ::testing::AssertionFailure() << "message does not match /" << why << "/: " << msg;
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << type << " accepted the parameters";
}

}  // namespace blocksim::test_support
