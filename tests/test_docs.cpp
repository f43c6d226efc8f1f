// The documentation's tables against the code they describe: a default changed in one place and
// not the other is a wrong answer for every reader of the docs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "usvplan/core/params.hpp"

namespace {

using namespace usvplan;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct DocRow {
  double def, lo, hi;
  bool integer;
};

TEST(Docs, ScenarioFormatParameterTableMatchesTheCode) {
  const std::string doc = slurp(std::filesystem::path(USVPLAN_SOURCE_DIR) / "docs/scenario-format.md");
  ASSERT_FALSE(doc.empty());
  // | `name` | default | [lo, hi] | yes / integer / (empty) | meaning |
  const std::regex row(R"(\n\| `(\w+)` \| ([-+0-9.eE]+) \| \[([-+0-9.eE]+), ([-+0-9.eE]+)\] \| *(\w*) *\|)");
  std::map<std::string, DocRow> rows;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    rows[m[1]] = {std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), !m[5].str().empty()};
  }
  const PlannerParams defaults;
  for (const ParamInfo& info : parameterTable()) {
    SCOPED_TRACE(info.name);
    const auto r = rows.find(info.name);
    ASSERT_NE(r, rows.end()) << "docs/scenario-format.md has no row for this parameter";
    EXPECT_EQ(r->second.def, defaults.*info.member);
    EXPECT_EQ(r->second.lo, info.min);
    EXPECT_EQ(r->second.hi, info.max);
    EXPECT_EQ(r->second.integer, info.integer);
  }
  EXPECT_EQ(rows.size(), parameterTable().size()) << "a documented parameter the code does not know";
}

}  // namespace
