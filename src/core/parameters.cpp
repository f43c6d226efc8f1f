#include "usvplan/core/parameters.hpp"

#include <cmath>
#include <fmt/format.h>


namespace usvplan {

std::string paramProblem(const ParamInfo& info, double value) {
  if (!std::isfinite(value)) return fmt::format("{} is not a finite number", value);
  if (value < info.min || value > info.max)
    return fmt::format("must be in [{}, {}], got {}", info.min, info.max, value);
  if (info.integer() && value != std::floor(value)) return fmt::format("must be a whole number, got {}", value);
  return {};
}

double effectiveValue(const ParamInfo& info, const ParamValues& values) {
  return values.find(info.name).value_or(info.default_value);
}

}  // namespace usvplan
