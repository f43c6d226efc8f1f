#pragma once
// Small helpers the reader tests share: a fresh scratch folder per test, and the message of
// the InputError a call throws.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/sim/parameter_catalog.hpp"

namespace usvplan::test_support {

/// A parameter's value in `values` (its default when not given); throws for an unknown name.
inline double param(const ParamValues& values, const std::string& name) {
  const ParamInfo* info = findParameter(name);
  if (info == nullptr) throw std::invalid_argument("no parameter " + name);
  return effectiveValue(*info, values);
}

/// An empty folder for the running test: temp/usvplan-<tag>-<pid>-<suite>-<test>.
inline std::filesystem::path perTestScratch(const std::string& tag) {
  namespace fs = std::filesystem;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       fmt::format("usvplan-{}-{}-{}-{}", tag, ::getpid(), info->test_suite_name(), info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The InputError `load` throws; fails the test, showing `text`, when it throws none.
inline InputError thrownInputError(const std::function<void()>& load, const std::string& text) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded, but should have been refused:\n" << text;
  return InputError("", "", "");
}

/// The InputError message `f` throws, or "(not refused)".
inline std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

}  // namespace usvplan::test_support
