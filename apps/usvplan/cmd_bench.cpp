// usvplan bench: placeholder until the command lands (registers nothing).
#include "commands.hpp"

namespace usvplan::cli {
Runner registerBench(CLI::App&) { return {}; }
}  // namespace usvplan::cli
