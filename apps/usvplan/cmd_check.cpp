// usvplan check: placeholder until the command lands (registers nothing).
#include "commands.hpp"

namespace usvplan::cli {
Runner registerCheck(CLI::App&) { return {}; }
}  // namespace usvplan::cli
