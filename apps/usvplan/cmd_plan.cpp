// usvplan plan: placeholder until the command lands (registers nothing).
#include "commands.hpp"

namespace usvplan::cli {
Runner registerPlan(CLI::App&) { return {}; }
}  // namespace usvplan::cli
