#pragma once
// Scenario files (format 1, docs/scenario-format.md) -> a validated Scenario.
//
// Every key is checked: its type, finiteness, range, and that it is known at all. A defect is
// refused with InputError(file, key path, problem), whose what() is the one line
// `FILE: KEY.PATH: problem (line N)`, e.g. `scene.yaml: ships[2].velocity: expected [x, y]`.
// yaml-cpp stays private to the library: nothing YAML leaks through this header.
#include <cstdint>
#include <filesystem>
#include <string>

#include "usvplan/env/current.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// Files nested deeper than this are refused before yaml-cpp sees them (its parser recurses,
/// so a hostile file could otherwise exhaust the stack). Real scenarios nest about 5 deep.
inline constexpr int kMaxScenarioNesting = 64;
/// Larger files are refused unread: a scenario is a few kilobytes.
inline constexpr std::uintmax_t kMaxScenarioBytes = 64u * 1024u * 1024u;

/// Reads and validates a scenario file. Relative file names inside it resolve against the
/// file's own folder; error messages name the file as given here.
Scenario loadScenario(const std::filesystem::path& file);

/// The same for YAML text in memory: relative file names resolve against `base_dir`, and
/// error messages (and Scenario::file) carry `display_name`.
Scenario loadScenarioFromString(const std::string& yaml, const std::filesystem::path& base_dir,
                                const std::string& display_name);

/// The scenario-file spelling of an eddy model: "spiral", "literal" or "lamb-oseen".
const char* eddyModelName(EddyModel model);

}  // namespace usvplan
