// btforge: plan, run, evolve and compare behavior trees for robot tasks.
#include <exception>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace btforge::cli;
  CLI::App app{"btforge: behavior trees for robot tasks, planned (PA-BT) and evolved (GA)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "btforge 0.1.0");
  std::map<const CLI::App*, CommandRun> commands;
  auto add = [&](CommandRun (*register_command)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRun run = register_command(app);
    commands[app.get_subcommands({})[before]] = std::move(run);
  };
  add(add_check_command);
  add(add_plan_command);
  add(add_run_command);
  add(add_show_command);
  add(add_evolve_command);
  add(add_compare_command);
  add(add_convert_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInvalid;  // --help exits 0; usage errors are invalid input
  }
  try {
    for (const CLI::App* sub : app.get_subcommands())
      if (auto it = commands.find(sub); it != commands.end()) return it->second();
  } catch (const std::exception& e) {
    std::cerr << "btforge: error: " << e.what() << '\n';
    return kExitRuntime;
  }
  return kExitInvalid;
}
