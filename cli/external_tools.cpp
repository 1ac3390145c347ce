#include "cli/external_tools.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace btforge::cli {
namespace {

std::string missing(const std::string& program) {
  const std::string probe = "command -v " + shell_quote(program) + " >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) return "'" + program + "' is not installed (make deps installs it)";
  return {};
}

std::string exit_problem(const std::string& program, int status) {
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "'" + program + "' failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
           ")";
  return {};
}

}  // namespace

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string run_with_input(const std::string& program, const std::string& args, const std::string& input,
                           const std::string& directory) {
  if (std::string e = missing(program); !e.empty()) return e;
  const std::string command =
      (directory.empty() ? std::string() : "cd " + shell_quote(directory) + " && ") + shell_quote(program) + " " + args;
  FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) return "cannot start '" + program + "'";
  const std::size_t written = std::fwrite(input.data(), 1, input.size(), pipe);
  const int status = ::pclose(pipe);
  if (written != input.size()) return "'" + program + "' did not read its input";
  return exit_problem(program, status);
}

std::string run_capturing(const std::string& program, const std::string& args, const std::string& input,
                          std::string& output, std::string* diagnostics) {
  output.clear();
  // A file, not a pipe: the child's few lines of warnings need no draining while it runs.
  const int errors_fd = diagnostics ? ::memfd_create("btforge-stderr", MFD_CLOEXEC) : -1;
  if (std::string e = missing(program); !e.empty()) return e;
  int to_child[2], from_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0) return "cannot start '" + program + "'";
  if (::pipe2(from_child, O_CLOEXEC) != 0) {
    ::close(to_child[0]);
    ::close(to_child[1]);
    return "cannot start '" + program + "'";
  }
  const std::string command = shell_quote(program) + " " + args;
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(to_child[0], STDIN_FILENO);
    ::dup2(from_child[1], STDOUT_FILENO);
    if (errors_fd >= 0) ::dup2(errors_fd, STDERR_FILENO);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(to_child[0]);
  ::close(from_child[1]);
  if (child < 0) {
    ::close(to_child[1]);
    ::close(from_child[0]);
    return "cannot start '" + program + "'";
  }
  // Feed and drain at once: a large picture would otherwise fill the pipe while we still write.
  std::size_t sent = 0;
  int in_fd = to_child[1];
  ::fcntl(in_fd, F_SETFL, O_NONBLOCK);  // a full pipe must not block us while the child writes
  if (input.empty()) {
    ::close(in_fd);
    in_fd = -1;
  }
  ::signal(SIGPIPE, SIG_IGN);
  char buffer[65536];
  bool open_out = true;
  while (open_out) {
    pollfd fds[2] = {{from_child[0], POLLIN, 0}, {in_fd, POLLOUT, 0}};
    if (::poll(fds, in_fd >= 0 ? 2 : 1, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (in_fd >= 0 && fds[1].revents) {
      const ssize_t n = ::write(in_fd, input.data() + sent, input.size() - sent);
      if (n > 0) sent += static_cast<std::size_t>(n);
      if (n < 0 && errno != EINTR && errno != EAGAIN) sent = input.size();  // the program stopped reading
      if (sent == input.size()) {
        ::close(in_fd);
        in_fd = -1;
      }
    }
    if (fds[0].revents) {
      const ssize_t n = ::read(from_child[0], buffer, sizeof buffer);
      if (n > 0)
        output.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        open_out = false;
    }
  }
  if (in_fd >= 0) ::close(in_fd);
  ::close(from_child[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {}
  if (errors_fd >= 0) {
    diagnostics->clear();
    ::lseek(errors_fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(errors_fd, buffer, sizeof buffer)) > 0;)
      diagnostics->append(buffer, static_cast<std::size_t>(n));
    ::close(errors_fd);
  }
  return exit_problem(program, status);
}

}  // namespace btforge::cli
