#pragma once
// Range checks for numeric flags, applied to the text before CLI11 converts it, so that "1e23",
// "-1", "nan" or "inf" never reach an integer or a probability. Messages are short sentences
// that main.cpp prints as "btforge: error: --episodes must be at least 1" (exit 2).
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace btforge::cli {

// A whole number in [lo, hi], decimal digits only. It rewrites the text to the number it read, so
// CLI11's own conversion after it never reads "010" as octal: add it with ->transform, not
// ->check (CLI11 hands a check a copy of the text). The same holds for seed_value.
CLI::Validator count_in(std::uint64_t lo, std::uint64_t hi);
// A finite number in [0, 1], in decimal notation (no blanks, no hexadecimal, no underflow).
CLI::Validator probability();
// A finite number > 0 (seconds, a timeout).
CLI::Validator positive_seconds();
// Any 64-bit unsigned whole number (a seed).
CLI::Validator seed_value();

// Not the empty string: `--tree "$UNSET"` must not read as "no --tree" (the planner's tree, a
// run saved nowhere). main.cpp adds it to every option that takes a value.
CLI::Validator non_empty();

// A value that is one of `values` but for its case is rewritten to its spelling there; anything
// else passes unchanged, for a later check that knows more (cli/worlds.cpp world_problem).
CLI::Validator spelled_as(std::vector<std::string> values);

// One of `values`, in any case ("PNG" is png): the value is rewritten to its spelling in
// `values`; anything else is refused with the list and the closest value.
CLI::Validator one_of(std::vector<std::string> values);

// "unknown command 'pln'; did you mean 'plan'? ..." when `word` (the first argument, not an
// option) names no subcommand of `app`; "" when it names one.
std::string unknown_command_message(const CLI::App& app, const std::string& word);

// "--episodes: must be at least 1" -> "--episodes must be at least 1", for App::failure_message;
// an option no command has gets the closest one of the command given ("--fromat": --format).
std::string flag_failure_message(const CLI::App* app, const CLI::Error& e);

}  // namespace btforge::cli
