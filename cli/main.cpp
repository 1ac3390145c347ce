// btforge: plan, run, evolve and compare behavior trees for robot tasks.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/full_binary.hpp"
#include "cli/json_errors.hpp"
#include "btforge/io/input_file.hpp"
#include "btforge/io/interrupt.hpp"

namespace {

int run_command(int argc, char** argv) {
  using namespace btforge::cli;
  // Ctrl-C and SIGTERM end every command with exit 130 (evolve stops at a consistent point
  // first); temporaries being written are removed (btforge/io/interrupt.hpp).
  btforge::io::install_interrupt_handlers();
  CLI::App app{"btforge: behavior trees for robot tasks, planned (PA-BT) and evolved (GA)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "btforge 0.1.0");
  if (kLeanBinary && !full_binary_present())
    app.footer(
        "This is the lean btforge without btforge-full beside it: only `plan` runs (to text, genome, json "
        "or dot); check, run, show, evolve, compare and convert need btforge-full in the same folder.");
  app.failure_message(flag_failure_message);
  std::map<const CLI::App*, CommandRun> commands;
  auto add = [&](CommandRun (*register_command)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRun run = register_command(app);
    commands[app.get_subcommands({})[before]] = std::move(run);
  };
  if constexpr (!kLeanBinary) add(add_check_command);
  add(add_plan_command);
  if constexpr (!kLeanBinary) {
    add(add_run_command);
    add(add_show_command);
    add(add_evolve_command);
    add(add_compare_command);
    add(add_convert_command);
  }
  // Every input file (domain, tree) is read up to this size (docs/commands.md "Files and safety").
  std::uint64_t max_input_mb = btforge::io::kDefaultMaxInputBytes >> 20;
  for (CLI::App* sub : app.get_subcommands({})) {
    sub->failure_message(flag_failure_message);
    sub->add_option("--max-input-mb", max_input_mb, "Largest input file (domain, tree) to read, in MiB")
        ->capture_default_str()
        ->transform(count_in(1, 1u << 20));
    for (CLI::Option* o : sub->get_options())
      if (o->get_type_size_max() > 0) o->check(non_empty());
  }

  // A misspelt command would otherwise read as "A subcommand is required".
  if (argc >= 2 && argv[1][0] != '-')
    if (const std::string unknown = unknown_command_message(app, argv[1]); !unknown.empty()) {
      std::cerr << unknown;
      return kExitInvalid;
    }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInvalid;  // --help exits 0; usage errors are invalid input
  }
  btforge::io::set_max_input_bytes(max_input_mb << 20);
  try {
    for (const CLI::App* sub : app.get_subcommands())
      if (auto it = commands.find(sub); it != commands.end()) return it->second();
  } catch (const std::exception& e) {
    std::cerr << "btforge: error: " << e.what() << '\n';
    return kExitRuntime;
  }
  return kExitInvalid;
}

// Standard output may be a full disk or a closed file: a command whose answer was not written
// has failed (exit 1, docs/commands.md), whatever it computed.
int check_stdout(int code) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return code;
  // The write that failed may have been long before: errno is named only when it is a write's.
  const int error = errno;
  const bool known =
      error == ENOSPC || error == EIO || error == EPIPE || error == EFBIG || error == EDQUOT || error == EBADF;
  std::cerr << "btforge: error: cannot write standard output" << (known ? ": " : "")
            << (known ? std::strerror(error) : "") << '\n';
  return code == btforge::cli::kExitOk ? btforge::cli::kExitRuntime : code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace btforge::cli;
  remember_arguments(argc, argv);
  // The lean front runs `plan` only; everything else is btforge-full's (cli/full_binary.hpp).
  if constexpr (kLeanBinary)
    if (hands_over(argc, argv)) return run_full_binary();
  const std::string command = argc >= 2 && argv[1][0] != '-' ? argv[1] : "";
  btforge::io::set_interrupt_stderr_note("btforge" + (command.empty() ? "" : " " + command) + ": interrupted\n");
  JsonErrorReport report(command, wants_json(argc, argv));
  const int code = run_command(argc, argv);
  report.finish(code);
  return check_stdout(code);
}
