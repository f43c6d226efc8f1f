// usvplan: plan and simulate the voyage of an unmanned surface vessel (see README.md).
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/coastline_reader.hpp"
#include "usvplan/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"usvplan: current-aware, COLREGs-aware path planning and simulation for unmanned surface vessels"};
  app.require_subcommand(1);
  // The version (project() in CMakeLists.txt, through the generated usvplan/version.hpp) and the
  // optional parts this build has (CMake options USVPLAN_WITH_OMPL, USVPLAN_WITH_GDAL, USVPLAN_WITH_GPSD).
#ifdef USVPLAN_HAVE_OMPL
  const std::string ompl = "yes";
#else
  const std::string ompl = "no (-DUSVPLAN_WITH_OMPL=OFF)";
#endif
  const std::string gdal = usvplan::s57Support();
#ifdef USVPLAN_HAVE_GPSD
  const std::string gpsd = "yes";
#else
  const std::string gpsd = "no (built without libgps)";
#endif
  app.set_version_flag("--version", std::string("usvplan ") + USVPLAN_VERSION + "\noptional parts: OMPL peer planners: " + ompl +
                                        "; S-57 charts: " + (gdal.empty() ? "no (built without GDAL)" : "yes, " + gdal) +
                                        "; gpsd client: " + gpsd);

  std::vector<std::pair<CLI::App*, usvplan::cli::Runner>> commands;
  auto add = [&](usvplan::cli::Runner (*reg)(CLI::App&)) {
    const auto before = app.get_subcommands({}).size();
    auto run = reg(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) commands.emplace_back(subs.back(), std::move(run));
  };
#define USVPLAN_ADD_COMMAND(Name) add(&usvplan::cli::register##Name);
  USVPLAN_CLI_COMMANDS(USVPLAN_ADD_COMMAND)
#undef USVPLAN_ADD_COMMAND

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // bad arguments are bad input
  }
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) return run();
  } catch (const usvplan::InputError& e) {
    std::cerr << "usvplan: " << e.what() << '\n';
    return 2;
  } catch (const usvplan::InfeasibleError& e) {
    std::cerr << "usvplan: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "usvplan: internal error: " << e.what() << '\n';
    return 3;
  }
  return 2;
}
