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

}  // namespace

std::string read_input_file(const std::string& path, std::string& content) {
  content.clear();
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
