#pragma once
// Pictures come from Debian's programs (Graphviz `dot`, gnuplot), fed through a pipe.
#include <string>

namespace btforge::cli {

// Runs `program` with `args` (already shell-quoted), writes `input` to its stdin and waits.
// Returns an empty string on success, else what went wrong (missing program, non-zero exit).
std::string run_with_input(const std::string& program, const std::string& args, const std::string& input);

// Single-quotes a word for /bin/sh.
std::string shell_quote(const std::string& word);

}  // namespace btforge::cli
