#pragma once
// Scenarios from YAML text for the loader tests: load one, take the refusal it raises, and edit
// a text in one place.
#include <gtest/gtest.h>

#include <string>

#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"

namespace usvplan::test_support {

/// The scenario a text describes, as if read from `file` in the working folder.
inline Scenario scenarioFromText(const std::string& yaml, const std::string& file = "inline.yaml") {
  return loadScenarioFromString(yaml, ".", file);
}

/// The InputError a text raises (fails the test when it loads).
inline InputError scenarioRefusal(const std::string& yaml, const std::string& file = "inline.yaml") {
  return thrownInputError([&] { (void)scenarioFromText(yaml, file); }, yaml);
}

/// `text` with the first `from` replaced by `to` (fails the test when `from` is not there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace usvplan::test_support
