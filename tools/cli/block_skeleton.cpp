#include "tools/cli/block_skeleton.h"

#include <cctype>

#include "framework/error.h"
#include "framework/text.h"
#include "framework/version.h"

namespace blocksim::cli {
namespace {

const char* const kHeader = R"(// @NAME@: a first-order lag (written by `blocksim new-block`; make it yours).
//   dx/dt = (K*u - x) / T,   y = x
// Ports: in u, out y (scalar). States: x [-], starting at x0.
// Parameters: K [-] gain, T [s] time constant (> 0), x0 [-] initial state.
// Partials: dy/dx = 1, d(dx/dt)/du = K/T, d(dx/dt)/dx = -1/T.
#pragma once

#include "framework/block.h"

namespace @SNAKE@ {

class @NAME@ : public blocksim::Block {
 public:
  static void declare_params(blocksim::ParamSchema& s);
  explicit @NAME@(const blocksim::Params& p);
  void outputs(const blocksim::Context& c) const override;
  void derivatives(const blocksim::Context& c) const override;
  void partials(const blocksim::Context& c, const blocksim::Partials& p) const override;

 private:
  double k_, t_;
  blocksim::InputPort u_;
  blocksim::OutputPort y_;
  blocksim::State x_;
};

}  // namespace @SNAKE@
)";

const char* const kSource = R"(#include "@SNAKE@.h"

#include "framework/error.h"
#include "framework/registry.h"

namespace @SNAKE@ {

void @NAME@::declare_params(blocksim::ParamSchema& s) {
  s.scalar("K", "-", "1", "gain")
      .scalar("T", "s", "1", "time constant, > 0")
      .scalar("x0", "-", "0", "initial state");
}

@NAME@::@NAME@(const blocksim::Params& p) : k_(p.scalar("K")), t_(p.scalar("T")) {
  if (!(t_ > 0)) throw blocksim::ParamError("T", "parameter 'T' must be > 0 s");
  u_ = declare_input("u", 1);
  // y is the state: it does not depend on u in the same instant (no algebraic loop).
  y_ = declare_output("y", 1, blocksim::Depends::none());
  x_ = declare_state("x", p.scalar("x0"), 1.0);
  declare_partials();
}

void @NAME@::outputs(const blocksim::Context& c) const { c.out(y_) = c.x(x_); }

void @NAME@::derivatives(const blocksim::Context& c) const { c.dx(x_) = (k_ * c.in(u_) - c.x(x_)) / t_; }

void @NAME@::partials(const blocksim::Context&, const blocksim::Partials& p) const {
  p.dy_dx(y_, x_) = 1;
  p.df_du(x_, u_) = k_ / t_;
  p.df_dx(x_, x_) = -1 / t_;
}

}  // namespace @SNAKE@

BLOCKSIM_REGISTER_BLOCK(@SNAKE@::@NAME@, "@NAME@", "@SNAKE@", "first-order lag: dx/dt = (K*u - x)/T, y = x")
)";

const char* const kTest = R"(// @NAME@ alone, through the block library as blocksim loads it.
#include <gtest/gtest.h>

#include "framework/plugin.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace {

using blocksim::testing::BlockHarness;

class @NAME@Test : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { blocksim::load_plugin(BLOCK_LIBRARY); }
};

TEST_F(@NAME@Test, DerivativeIsTheLagFormula) {
  BlockHarness h("@NAME@", {{"K", "2"}, {"T", "0.5"}});
  h.set_input("u", 1.0);
  h.set_state("x", 0.5);
  h.derivatives(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.5);
  EXPECT_DOUBLE_EQ(h.derivative("x"), (2 * 1.0 - 0.5) / 0.5);
}

TEST_F(@NAME@Test, PartialsMatchFiniteDifferences) {
  BlockHarness h("@NAME@", {{"K", "3"}, {"T", "0.2"}});
  h.set_input("u", 0.7);
  h.set_state("x", -0.4);
  EXPECT_TRUE(blocksim::testing::partials_mismatches(h, 0.0).empty());
}

TEST_F(@NAME@Test, RejectsANonPositiveTimeConstant) {
  EXPECT_ANY_THROW(BlockHarness("@NAME@", {{"T", "0"}}));
}

}  // namespace
)";

const char* const kCMake = R"(# The @NAME@ block library, built against an installed blocksim:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<blocksim prefix> && cmake --build build
#   ctest --test-dir build
#   blocksim blocks --plugin build/lib@SNAKE@_blocks.so
cmake_minimum_required(VERSION 3.24)
project(@SNAKE@_blocks LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(blocksim @VERSION@ CONFIG REQUIRED)
find_package(GTest REQUIRED)

blocksim_add_block_library(@SNAKE@_blocks SOURCES @SNAKE@.cpp)

enable_testing()
include(GoogleTest)
add_executable(@SNAKE@_test @SNAKE@_test.cpp)
target_link_libraries(@SNAKE@_test PRIVATE blocksim::testing GTest::gtest_main)
target_compile_definitions(@SNAKE@_test PRIVATE BLOCK_LIBRARY="$<TARGET_FILE:@SNAKE@_blocks>")
add_dependencies(@SNAKE@_test @SNAKE@_blocks)
gtest_discover_tests(@SNAKE@_test)
)";

std::string fill(std::string text, const std::string& name, const std::string& snake) {
  const std::pair<const char*, std::string> fields[] = {
      {"@NAME@", name}, {"@SNAKE@", snake}, {"@VERSION@", BLOCKSIM_VERSION_STRING}};
  for (const auto& [key, value] : fields)
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, std::string(key).size(), value);
  return text;
}

}  // namespace

std::string snake_case(const std::string& pascal_case) {
  std::string out;
  for (size_t i = 0; i < pascal_case.size(); ++i) {
    const char ch = pascal_case[i];
    if (std::isupper(static_cast<unsigned char>(ch)) && i > 0) out += '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return out;
}

std::vector<SkeletonFile> block_skeleton(const std::string& name) {
  // PascalCase: a capital letter, then letters and digits (no std::regex: it recurses
  // once per character, and the name comes from the command line).
  const bool pascal = !name.empty() && name[0] >= 'A' && name[0] <= 'Z' && is_identifier(name) &&
                      name.find('_') == std::string::npos;
  if (!pascal)
    throw InputError("new-block: the block type name must be PascalCase (a capital letter, then letters and digits), got '" +
                     name + "'");
  const std::string snake = snake_case(name);
  return {{snake + ".h", fill(kHeader, name, snake)},
          {snake + ".cpp", fill(kSource, name, snake)},
          {snake + "_test.cpp", fill(kTest, name, snake)},
          {"CMakeLists.txt", fill(kCMake, name, snake)}};
}

}  // namespace blocksim::cli
