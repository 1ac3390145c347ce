#pragma once
// One file per subcommand; each registers its options on `app` and returns what runs it.
#include <functional>

#include <CLI/CLI.hpp>

namespace btforge::cli {

using CommandRun = std::function<int()>;

CommandRun add_check_command(CLI::App& app);
CommandRun add_run_command(CLI::App& app);
CommandRun add_show_command(CLI::App& app);
CommandRun add_plan_command(CLI::App& app);
CommandRun add_evolve_command(CLI::App& app);
CommandRun add_compare_command(CLI::App& app);
CommandRun add_convert_command(CLI::App& app);

}  // namespace btforge::cli
