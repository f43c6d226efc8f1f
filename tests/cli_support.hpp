#pragma once
// Running the usvplan program from a test: a per-process scratch folder, the program's exit
// code and its captured stdout and stderr (neither is a terminal, so no progress line).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace usvplan::cli_test {

struct CliRun {
  int code{-1};  ///< exit status; -1 when the program did not exit normally (a signal)
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The source tree's scenarios/ folder.
inline const std::filesystem::path kScenes = std::filesystem::path(USVPLAN_SOURCE_DIR) / "scenarios";

inline std::string quoted(const std::filesystem::path& p) {
  // Appended, not "'" + path + "'": GCC 12 misreports that as -Wrestrict (bug 105329).
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

/// An empty folder of this process for `tag`, made on first use.
inline std::filesystem::path scratchDir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("usvplan-" + tag + "-" + std::to_string(::getpid()));
  static thread_local std::string made;  // tags already cleared by this thread
  if (made.find("|" + tag + "|") == std::string::npos) {
    fs::remove_all(d);
    made += "|" + tag + "|";
  }
  fs::create_directories(d);
  return d;
}

/// Runs `usvplan ARGS` in `cwd` (relative file names in ARGS resolve there).
inline CliRun runCli(const std::string& args, const std::filesystem::path& cwd) {
  const std::filesystem::path out = cwd / "stdout.txt", err = cwd / "stderr.txt";
  const std::string cmd = "cd " + quoted(cwd) + " && '" + USVPLAN_CLI + "' " + args + " >" + quoted(out) + " 2>" + quoted(err);
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace usvplan::cli_test
