#pragma once
// Test helpers: a private temporary folder per test, the path of ../shared/data, Eigen comparisons.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "core/error.h"

namespace hamilton::testing {

// A fresh, empty folder for the running test (removed at the start of the next run of that test);
// called from a suite's SetUpTestSuite, a folder of that suite and this process.
std::filesystem::path TempDir();

// The absolute path of `relative` inside ../shared/data, or an empty path when that folder is
// absent.
std::filesystem::path SharedData(const std::string& relative);

}  // namespace hamilton::testing

namespace hamilton::testing {

// The message of the InputError that f() throws, or "" when it throws none.
template <typename F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace hamilton::testing

// Skips the test with a clear message when a file of ../shared/data is missing.
#define HAMILTON_REQUIRE_SHARED(path_var, relative)                                 \
  const std::filesystem::path path_var = ::hamilton::testing::SharedData(relative); \
  if (path_var.empty() || !std::filesystem::exists(path_var))                       \
  GTEST_SKIP() << "needs ../shared/data/" << (relative) << " (absent on this machine)"

#define EXPECT_MATRIX_NEAR(a, b, tol)                     \
  EXPECT_TRUE(((a) - (b)).cwiseAbs().maxCoeff() <= (tol)) \
      << "expected\n"                                     \
      << (b) << "\ngot\n"                                 \
      << (a) << "\n(tolerance " << (tol) << ")"
