#include "btforge/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace btforge::io {
namespace {
std::atomic<std::uint64_t> g_max_input{kDefaultMaxInputBytes};
}

void set_max_input_bytes(std::uint64_t bytes) { g_max_input = bytes; }
std::uint64_t max_input_bytes() { return g_max_input; }

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1ull << 10) && bytes % (1ull << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

namespace {

// Where the symbolic link `path` points, control characters as \xNN (the text reaches a
// terminal); empty when `path` is no symbolic link.
std::string link_target(const std::string& path) {
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) != 0 || !S_ISLNK(lst.st_mode)) return {};
  char buffer[4096];
  const ssize_t n = ::readlink(path.c_str(), buffer, sizeof buffer);
  if (n <= 0) return "?";
  std::string out;
  static const char hex[] = "0123456789abcdef";
  for (ssize_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(buffer[i]);
    if (c < 0x20 || c == 0x7f)
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else
      out += static_cast<char>(c);
  }
  return out;
}

// A name for a descriptor the caller already holds (a shell pipe: `cat d.yaml | btforge check
// /dev/stdin`, `<(...)`): whatever it is, it is open at the other end, and reading it never blocks
// in open().
bool names_a_descriptor(const std::string& path) {
  return path == "/dev/stdin" || path.rfind("/dev/fd/", 0) == 0 || path.rfind("/proc/self/fd/", 0) == 0;
}

// What a file that no input can be is, for the error: a FIFO blocks open() until a writer comes,
// a socket cannot be opened, a disk holds no domain. A character device is read up to the cap
// (/dev/zero is an error after the cap, /dev/null an empty file: input_file.hpp).
const char* special_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return nullptr;
}

}  // namespace

std::string read_input_file(const std::string& path, std::string& content) {
  content.clear();
  // Decided by name, before open(), which on a FIFO waits for a writer that may never come.
  if (struct stat named{}; !names_a_descriptor(path) && ::stat(path.c_str(), &named) == 0)
    if (const char* kind = special_kind(named.st_mode))
      return std::string("is ") + kind + ", not a regular file (give the file itself, or /dev/stdin for a pipe)";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    // The user named a link, not its target: say which of the two is missing.
    if (error == ENOENT)
      if (const std::string target = link_target(path); !target.empty())
        return "is a symbolic link to nothing ('" + target + "' does not exist)";
    return std::string("cannot open: ") + std::strerror(error);
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    if (const std::string target = link_target(path); !target.empty())
      return "is a symbolic link to a directory ('" + target + "'), not a file";
    return "is a directory, not a file";
  }
  const std::uint64_t cap = g_max_input;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      content.clear();
      return std::string("cannot read: ") + std::strerror(error);
    }
    if (n == 0) break;
    content.append(buffer, static_cast<std::size_t>(n));
    if (content.size() > cap) {
      ::close(fd);
      content.clear();
      return "is larger than the " + size_text(cap) + " input limit (raise it with --max-input-mb)";
    }
  }
  ::close(fd);
  return {};
}

}  // namespace btforge::io
