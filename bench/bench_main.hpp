#pragma once
// The benches' exit codes, as the CLI's (DESIGN.md): 0 done, 2 bad input, 1 anything else
// that went wrong; a failure is one line on stderr, "<bench>: <what>".
#include <cstdio>
#include <exception>

#include "usvplan/core/error.hpp"

namespace usvplan::bench_main {

/// Runs the bench's `body` (returning its exit code) and turns what it throws into the exit code.
template <class Body>
int guarded(const char* bench, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", bench, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", bench, e.what());
    return 1;
  }
}

}  // namespace usvplan::bench_main
