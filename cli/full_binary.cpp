#include "cli/full_binary.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/exit_codes.hpp"

namespace btforge::cli {
namespace {
std::vector<char*> arguments;

// The folder of this executable, found through /proc/self/exe so that a btforge started through
// a symlink or from PATH still finds the btforge-full installed beside it.
std::string own_folder() {
  std::string buf(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  buf.resize(static_cast<std::size_t>(n));
  const auto slash = buf.rfind('/');
  return slash == std::string::npos ? std::string() : buf.substr(0, slash + 1);
}
}  // namespace

void remember_arguments(int argc, char** argv) { arguments.assign(argv, argv + argc); }

bool hands_over(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "plan") return false;
  if (argc >= 2 && argv[1][0] != '-') return true;
  // Not a command (--help, --version, nothing): btforge-full's answer lists every command.
  return full_binary_present();
}

bool full_binary_present() { return ::access((own_folder() + "btforge-full").c_str(), X_OK) == 0; }

int run_full_binary() {
  const std::string folder = own_folder();
  const std::string full = folder + "btforge-full";
  std::vector<char*> argv = arguments;
  if (argv.empty()) argv.push_back(const_cast<char*>("btforge"));
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  ::execv(full.c_str(), argv.data());
  std::cerr << "btforge: error: this command needs " << (folder.empty() ? std::string("btforge-full") : full)
            << ", which could not be started (" << std::strerror(errno)
            << "); it is built and installed beside btforge\n";
  return kExitRuntime;
}

}  // namespace btforge::cli
