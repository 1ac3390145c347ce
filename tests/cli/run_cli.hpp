#pragma once
// Runs the btforge binary the way a user does and captures exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace btforge::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command in the source tree (so domain paths are relative to it), stdin empty.
inline CliResult run_shell(const std::string& command) {
  static int counter = 0;
  const std::string base =
      ::testing::TempDir() + "btforge_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string cmd =
      std::string("cd ") + BTFORGE_SOURCE_DIR + " && " + command + " >" + base + ".out 2>" + base + ".err </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_all(base + ".out");
  r.err = read_all(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// An empty directory of its own for a test, under the test temporary directory.
inline std::string fresh_test_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "btforge_cli_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `args` is appended to the binary path as shell words (quote them yourself when needed).
inline CliResult run_cli(const std::string& args) { return run_shell(std::string(BTFORGE_BINARY) + " " + args); }

}  // namespace btforge::testing
