#pragma once
// Pictures come from Debian's programs (Graphviz `dot`, gnuplot), fed through a pipe.
#include <string>

namespace btforge::cli {

// Runs `program` with `args` (already shell-quoted), writes `input` to its stdin and waits; in
// `directory` when one is given. Returns an empty string on success, else what went wrong
// (missing program, non-zero exit).
std::string run_with_input(const std::string& program, const std::string& args, const std::string& input,
                           const std::string& directory = "");

// The same, with the program's standard output captured into `output` (so that the caller writes
// it with io::write_file_atomically: the program never opens the user's path itself). With
// `diagnostics`, the program's standard error is captured there too (the caller prefixes it).
std::string run_capturing(const std::string& program, const std::string& args, const std::string& input,
                          std::string& output, std::string* diagnostics = nullptr);

// Single-quotes a word for /bin/sh.
std::string shell_quote(const std::string& word);

}  // namespace btforge::cli
