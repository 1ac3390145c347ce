#include "cli/external_tools.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

namespace btforge::cli {

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string run_with_input(const std::string& program, const std::string& args, const std::string& input) {
  const std::string probe = "command -v " + shell_quote(program) + " >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) return "'" + program + "' is not installed (make deps installs it)";
  const std::string command = shell_quote(program) + " " + args;
  FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) return "cannot start '" + program + "'";
  const std::size_t written = std::fwrite(input.data(), 1, input.size(), pipe);
  const int status = ::pclose(pipe);
  if (written != input.size()) return "'" + program + "' did not read its input";
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "'" + program + "' failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  return {};
}

}  // namespace btforge::cli
