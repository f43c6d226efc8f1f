// usvplan simulate: placeholder until the command lands (registers nothing).
#include "commands.hpp"

namespace usvplan::cli {
Runner registerSimulate(CLI::App&) { return {}; }
}  // namespace usvplan::cli
